#include "autotelic/learn/network_codec.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {
namespace {

constexpr char kMagic[8] = {'A', 'T', 'L', 'S', 'R', 'N', '\r', '\n'};
constexpr std::uint32_t kSizeCount = 6;       // version 2
constexpr std::uint32_t kSizeCountValue = 7;  // version 3: and the value bank

void put_tensors(core::ByteWriter& out, const SrnTensors& t, bool with_value) {
  for (const std::vector<float>* v :
       {&t.w_min_h, &t.w_s_h, &t.w_c_h, &t.b_h, &t.w_h_mout, &t.b_mout, &t.w_h_p, &t.b_p}) {
    out.put_floats(*v);
  }
  if (!with_value) return;
  out.put_floats(t.w_h_v);
  out.put_floats(t.b_v);
}

bool get_tensors(core::ByteReader& r, SrnTensors& t) {
  for (std::vector<float>* v :
       {&t.w_min_h, &t.w_s_h, &t.w_c_h, &t.b_h, &t.w_h_mout, &t.b_mout, &t.w_h_p, &t.b_p, &t.w_h_v, &t.b_v}) {
    if (!r.get_floats(*v)) return false;
  }
  return true;
}

// A learner's own named tensors (version 5), all of the bytes before the checksum.
bool get_extra(core::ByteReader& r, std::vector<NamedTensor>& extra) {
  constexpr std::uint32_t kMaxTensors = 256, kMaxName = 128;
  std::uint32_t count = 0;
  if (!r.get(count) || count > kMaxTensors) return false;
  for (std::uint32_t k = 0; k < count; ++k) {
    NamedTensor t;
    std::uint32_t length = 0;
    std::uint64_t values = 0;
    if (!r.get(length) || length > kMaxName || r.remaining() < length) return false;
    t.name.resize(length);
    if (!r.take(t.name.data(), length) || !r.get(values)) return false;
    if (r.remaining() < sizeof(std::uint64_t) ||
        values > (r.remaining() - sizeof(std::uint64_t)) / sizeof(float))
      return false;
    t.values.resize(static_cast<std::size_t>(values));
    if (!r.get_floats(t.values)) return false;
    extra.push_back(std::move(t));
  }
  return r.remaining() == sizeof(std::uint64_t);
}

}  // namespace

void put_banks(core::ByteWriter& out, const core::BankLayout& layout) {
  out.put<std::uint32_t>(static_cast<std::uint32_t>(layout.banks.size()));
  for (const core::Bank& b : layout.banks) {
    out.put<std::uint32_t>(static_cast<std::uint32_t>(b.name.size()));
    out.put_raw(b.name);
    out.put<std::int32_t>(b.width);
    out.put<std::int32_t>(b.height);
    out.put<std::uint8_t>(b.predicted ? 1 : 0);
  }
}

bool get_banks(core::ByteReader& in, core::BankLayout& layout) {
  constexpr std::uint32_t kMaxBanks = 64, kMaxName = 64;
  std::uint32_t count = 0;
  if (!in.get(count) || count > kMaxBanks) return false;
  layout = {};
  for (std::uint32_t k = 0; k < count; ++k) {
    core::Bank b;
    std::uint32_t length = 0;
    std::uint8_t predicted = 0;
    if (!in.get(length) || length > kMaxName || in.remaining() < length) return false;
    for (std::uint32_t i = 0; i < length; ++i) {
      char ch = 0;
      if (!in.get(ch)) return false;
      b.name += ch;
    }
    if (!in.get(b.width) || !in.get(b.height) || !in.get(predicted) || predicted > 1 || b.width < 1 ||
        b.height < 1 || b.width > (1 << 20) || b.height > (1 << 20) ||
        static_cast<long long>(b.width) * b.height > (1 << 20))
      return false;
    b.predicted = predicted == 1;
    b.s_offset = layout.s_size;
    layout.s_size += b.size();
    if (b.predicted) {
      b.p_offset = layout.p_size;
      layout.p_size += b.size();
    }
    layout.banks.push_back(std::move(b));
  }
  return true;
}

std::string encode_network(const Srn& net, std::span<const NamedTensor> extra) {
  core::ByteWriter out;
  append_network(net, out, extra);
  return out.bytes();
}

void append_network(const Srn& net, core::ByteWriter& out, std::span<const NamedTensor> extra) {
  const SrnParams& p = net.params;
  const bool with_value = p.value > 0;
  const std::size_t start = out.size();
  const bool with_extra = !extra.empty();
  const bool with_banks = !net.banks.banks.empty() || with_extra;
  out.put_raw(std::string_view(kMagic, sizeof kMagic));
  out.put<std::uint32_t>(with_extra   ? kNetworkFormatExtra
                         : with_banks ? kNetworkFormatBanks
                         : with_value ? kNetworkFormatVersion
                                      : kNetworkFormatNoValue);
  out.put<std::uint32_t>(with_value ? kSizeCountValue : kSizeCount);
  for (int s : {p.motor_in, p.state, p.context, p.hidden, p.motor_out, p.prediction})
    out.put<std::int32_t>(s);
  if (with_value) out.put<std::int32_t>(p.value);
  if (with_banks) put_banks(out, net.banks);
  out.put<float>(p.init_range);
  out.put<float>(p.momentum);
  out.put<float>(p.flat_spot);
  put_tensors(out, net.w, with_value);
  put_tensors(out, net.dw, with_value);
  if (with_extra) {
    out.put<std::uint32_t>(static_cast<std::uint32_t>(extra.size()));
    for (const NamedTensor& t : extra) {
      out.put<std::uint32_t>(static_cast<std::uint32_t>(t.name.size()));
      out.put_raw(t.name);
      out.put<std::uint64_t>(t.values.size());
      out.put_floats(t.values);
    }
  }
  out.put<std::uint64_t>(core::checksum64(std::string_view(out.bytes()).substr(start)));
}

bool decode_network(const std::string& bytes, Srn& net, std::string& error) {
  constexpr std::size_t kHeader = sizeof kMagic + 8;
  if (bytes.size() < kHeader + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    error = "not an autotelic network file (bad magic number or too short)";
    return false;
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
#ifndef AUTOTELIC_FUZZING  // fuzz builds skip the checksum so that the fuzzer reaches the parser behind it
  if (stored != core::checksum64(std::string_view(bytes.data(), bytes.size() - sizeof stored))) {
    error = "checksum mismatch: the file is truncated or corrupted";
    return false;
  }
#endif
  core::ByteReader r(bytes, sizeof kMagic);
  std::uint32_t version = 0, count = 0;
  r.get(version);
  r.get(count);
  if (version != kNetworkFormatVersion && version != kNetworkFormatNoValue &&
      version != kNetworkFormatBanks && version != kNetworkFormatExtra) {
    error = "format version " + std::to_string(version) + ", this build reads versions " +
            std::to_string(kNetworkFormatNoValue) + " to " + std::to_string(kNetworkFormatExtra);
    return false;
  }
  const bool listed_banks = version == kNetworkFormatBanks || version == kNetworkFormatExtra;
  const bool any_count = listed_banks && (count == kSizeCount || count == kSizeCountValue);
  const std::uint32_t expected_count = version == kNetworkFormatVersion ? kSizeCountValue : kSizeCount;
  if (count != expected_count && !any_count) {
    error = "unexpected header (" + std::to_string(count) + " sizes)";
    return false;
  }
  std::array<std::int32_t, kSizeCountValue> sizes{};
  for (std::uint32_t k = 0; k < count; ++k) {
    if (!r.get(sizes[k]) || sizes[k] < 1 || sizes[k] > (1 << 20)) {
      error = "bad network sizes in the header";
      return false;
    }
  }
  if (count == kSizeCountValue && sizes[6] != 1) {
    error = "the value bank must have 1 unit (got " + std::to_string(sizes[6]) + ")";
    return false;
  }
  if (sizes[0] > kMaxMotorIn) {  // the paper's robot's one unit, or a mobile one's turn and drive
    error = "the motor input bank must have 1 or 2 units (got " + std::to_string(sizes[0]) + ")";
    return false;
  }
  SrnParams p;
  p.motor_in = sizes[0];
  p.state = sizes[1];
  p.context = sizes[2];
  p.hidden = sizes[3];
  p.motor_out = sizes[4];
  p.prediction = sizes[5];
  p.value = count == kSizeCountValue ? sizes[6] : 0;
  core::BankLayout banks;
  if (listed_banks) {
    if (!get_banks(r, banks)) {
      error = "bad bank layout in the header";
      return false;
    }
    if (!banks.banks.empty() && (banks.s_size != p.state || banks.p_size != p.prediction)) {
      error = "the bank layout (" + banks.describe() + ") does not match the network sizes " +
              std::to_string(p.state) + "/" + std::to_string(p.prediction) + " (state/prediction)";
      return false;
    }
  }
  if (!r.get(p.init_range) || !r.get(p.momentum) || !r.get(p.flat_spot)) {
    error = "truncated header";
    return false;
  }
  // The payload's length must match the sizes exactly before anything is allocated from them.
  const std::size_t per_set = static_cast<std::size_t>(p.motor_in + p.state + p.context + 1) * p.hidden +
                              static_cast<std::size_t>(p.hidden + 1) * (p.motor_out + p.prediction + p.value);
  const std::size_t tensors = 2 * per_set * sizeof(float) + sizeof(std::uint64_t);
  if (version == kNetworkFormatExtra ? r.remaining() < tensors : r.remaining() != tensors) {
    error = "file length does not match the network sizes in its header";
    return false;
  }
  core::Rng unused(0);
  Srn loaded = make_srn(p, unused);
  if (!get_tensors(r, loaded.w) || !get_tensors(r, loaded.dw)) {
    error = "truncated tensors";
    return false;
  }
  if (version == kNetworkFormatExtra && !get_extra(r, loaded.extra)) {
    error = "bad or truncated extra tensors";
    return false;
  }
  loaded.banks = std::move(banks);
  net = std::move(loaded);
  return true;
}

std::string first_non_finite_tensor(const Srn& net) {
  const std::pair<const char*, const std::vector<float>*> tensors[] = {
      {"w_min_h", &net.w.w_min_h},      {"w_s_h", &net.w.w_s_h},
      {"w_c_h", &net.w.w_c_h},          {"b_h", &net.w.b_h},
      {"w_h_mout", &net.w.w_h_mout},    {"b_mout", &net.w.b_mout},
      {"w_h_p", &net.w.w_h_p},          {"b_p", &net.w.b_p},
      {"w_h_v", &net.w.w_h_v},          {"b_v", &net.w.b_v},
      {"prediction", &net.prediction},  {"motor_out", &net.motor_out},
      {"pred_hidden", &net.pred_hidden}};
  for (const auto& [name, t] : tensors) {
    // One pass without early exit vectorises; a non-finite float has all exponent bits set.
    std::uint32_t bad = 0;
    for (float v : *t)
      bad |= static_cast<std::uint32_t>((std::bit_cast<std::uint32_t>(v) & 0x7f800000u) == 0x7f800000u);
    if (bad != 0) return name;
  }
  return "";
}

}  // namespace autotelic::learn
