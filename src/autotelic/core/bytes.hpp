#pragma once
// Little-endian binary encoding for the project's files (saved networks, checkpoints): a writer that appends
// plain values, and a reader that checks every read against the end of its bytes and never throws.

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace autotelic::core {

static_assert(std::endian::native == std::endian::little, "autotelic's files are little-endian");

/// Appends values to a byte string.
class ByteWriter {
 public:
  ByteWriter() = default;
  /// Writes into `reuse`, emptied first: its capacity is kept, so a writer made again and again on the same
  /// buffer does not allocate (large fresh allocations cost page faults).
  explicit ByteWriter(std::string&& reuse) : out_(std::move(reuse)) { out_.clear(); }
  /// Starts a block: a u64 length, filled in by end_block(start) once the block's bytes are appended.
  std::size_t begin_block() {
    put<std::uint64_t>(0);
    return out_.size();
  }
  void end_block(std::size_t start) {
    const std::uint64_t n = out_.size() - start;
    std::memcpy(out_.data() + start - sizeof n, &n, sizeof n);
  }
  std::size_t size() const { return out_.size(); }
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  /// The floats of `v`, without a length.
  void put_floats(const std::vector<float>& v) {
    if (v.empty()) return;  // data() may be null
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  }
  /// A u64 length, then the bytes.
  void put_bytes(std::string_view s) {
    put<std::uint64_t>(s.size());
    out_.append(s);
  }
  void put_raw(std::string_view s) { out_.append(s); }
  const std::string& bytes() const { return out_; }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

/// Reads values from a byte string; a read past the end returns false and leaves the value alone.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes, std::size_t pos = 0) : bytes_(bytes), pos_(pos) {}
  template <class T>
  bool get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (remaining() < sizeof(T)) return false;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  /// Copies the next `n` bytes to `to`.
  bool take(void* to, std::size_t n) {
    if (remaining() < n) return false;
    std::memcpy(to, bytes_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  /// Fills `v` (already sized) with floats.
  bool get_floats(std::vector<float>& v) {
    const std::size_t n = v.size() * sizeof(float);
    if (remaining() < n) return false;
    if (n == 0) return true;  // an empty tensor (no value unit): its data() may be null, not memcpy's to take
    std::memcpy(v.data(), bytes_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  /// A u64 length then that many bytes, at most `max_len`.
  bool get_bytes(std::string_view& s, std::size_t max_len) {
    std::uint64_t n = 0;
    if (!get(n) || n > max_len || n > remaining()) return false;
    s = bytes_.substr(pos_, n);
    pos_ += n;
    return true;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t pos() const { return pos_; }

 private:
  std::string_view bytes_;
  std::size_t pos_;
};

}  // namespace autotelic::core
