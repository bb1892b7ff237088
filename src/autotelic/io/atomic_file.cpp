#include "autotelic/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace autotelic::io {
namespace {

constexpr std::size_t kBufferBytes = std::size_t{1} << 16;  // large files (recordings) stream through this

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) error_ = "cannot write " + tmp_;
  buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(tmp_.c_str());
  }
}

void AtomicFile::write_all(const char* data, std::size_t size) {
  for (std::size_t done = 0; error_.empty() && done < size;) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n <= 0) error_ = "cannot write " + tmp_ + " (disk full?)";
    done += n > 0 ? static_cast<std::size_t>(n) : 0;
  }
}

void AtomicFile::flush() {
  write_all(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void AtomicFile::append(std::string_view bytes) {
  if (!error_.empty()) return;
  if (buffer_.size() + bytes.size() > kBufferBytes) flush();
  if (bytes.size() >= kBufferBytes) {
    write_all(bytes.data(), bytes.size());  // a large piece goes straight through, not copied
    return;
  }
  buffer_.append(bytes);
}

std::string AtomicFile::commit(bool durable) {
  if (fd_ < 0) return error_;
  flush();
  if (error_.empty() && durable && ::fsync(fd_) != 0) error_ = "cannot write " + tmp_ + " (disk full?)";
  if (::close(fd_) != 0 && error_.empty()) error_ = "cannot write " + tmp_ + " (disk full?)";
  fd_ = -1;
  if (error_.empty() && std::rename(tmp_.c_str(), path_.c_str()) != 0) error_ = "cannot rename " + tmp_;
  if (!error_.empty()) {
    ::unlink(tmp_.c_str());
    return error_;
  }
  if (!durable) return "";
  const std::string dir = std::filesystem::path(path_).parent_path().string();
  return sync_folder(dir.empty() ? "." : dir);
}

std::string write_atomic(const std::string& path, std::string_view bytes, bool durable) {
  AtomicFile file(path);
  file.append(bytes);
  return file.commit(durable);
}

std::string sync_folder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return "cannot open folder " + dir;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok ? "" : "cannot sync folder " + dir;
}

std::string write_folder(const std::string& dir, const std::string& tmp,
                         const std::vector<std::pair<std::string, std::string>>& files, bool replace) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) return "cannot create " + tmp + ": " + ec.message();
  std::string e;
  for (const auto& [name, bytes] : files) {
    if (e.empty()) e = write_atomic((fs::path(tmp) / name).string(), bytes);
  }
  if (e.empty()) {
    if (replace) {
      fs::remove_all(dir, ec);
    } else {
      fs::remove(dir, ec);  // an empty folder only
    }
    ec.clear();
    fs::rename(tmp, dir, ec);
    if (ec) e = "cannot create " + dir + ": " + ec.message();
  }
  if (!e.empty()) {
    fs::remove_all(tmp, ec);
    return e;
  }
  const fs::path parent = fs::path(dir).parent_path();
  return sync_folder(parent.empty() ? "." : parent.string());
}

std::string read_file(const std::string& path, std::string& out) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path + ": is a folder, not a file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": cannot read";
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return path + ": cannot read";
  out = std::move(s).str();
  return "";
}

}  // namespace autotelic::io
