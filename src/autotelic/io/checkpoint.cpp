#include "autotelic/io/checkpoint.hpp"

#include <array>
#include <cmath>
#include <cstring>

#include "autotelic/core/rng.hpp"
#include "autotelic/learn/network_codec.hpp"

namespace autotelic::io {
using experiment::Config;
using experiment::RunState;
using experiment::TrialRecord;
namespace {

constexpr char kMagic[8] = {'A', 'T', 'L', 'C', 'K', 'P', 'T', '\n'};
constexpr std::size_t kMaxControllerBytes = std::size_t{1} << 31;

void put_record(core::ByteWriter& out, const TrialRecord& r) {
  out.put<std::int32_t>(r.trial);
  out.put<std::int32_t>(r.steps);
  for (double v : {r.score, r.bearing_score, r.visible, r.tss, r.tau_mean, r.interest_mean}) out.put(v);
  out.put<std::uint8_t>(r.has_value ? 1 : 0);
  for (double v : {r.value_mean, r.td_error_mean}) out.put(v);
  for (int v : {r.reward_pos, r.reward_neg, r.reward_zero}) out.put<std::int32_t>(v);
  out.put<std::int32_t>(r.bodies);
  for (int b = 0; b < r.bodies; ++b) {
    for (double v : {r.body[b].in_view, r.body[b].centred, r.body[b].attention}) out.put(v);
  }
  out.put<std::int32_t>(r.banks);
  for (int k = 0; k < r.banks; ++k) out.put(r.bank_tss[static_cast<std::size_t>(k)]);
}

bool get_record(core::ByteReader& in, TrialRecord& r) {
  std::int32_t trial = 0, steps = 0, pos = 0, neg = 0, zero = 0;
  bool ok = in.get(trial) && in.get(steps);
  for (double* v : {&r.score, &r.bearing_score, &r.visible, &r.tss, &r.tau_mean, &r.interest_mean})
    ok = ok && in.get(*v);
  std::uint8_t has_value = 0;
  ok = ok && in.get(has_value) && has_value <= 1 && in.get(r.value_mean) && in.get(r.td_error_mean);
  r.has_value = has_value == 1;
  ok = ok && in.get(pos) && in.get(neg) && in.get(zero);
  std::int32_t bodies = 0;
  ok = ok && in.get(bodies) && bodies >= 0 && bodies <= sim::kMaxBodies;
  if (!ok) return false;
  r.bodies = bodies;
  for (int b = 0; b < r.bodies; ++b) {
    for (double* v : {&r.body[b].in_view, &r.body[b].centred, &r.body[b].attention}) ok = ok && in.get(*v);
  }
  std::int32_t banks = 0;
  ok = ok && in.get(banks) && banks >= 0 && banks <= agent::kMaxBanks;
  if (!ok) return false;
  r.banks = banks;
  for (int k = 0; k < r.banks; ++k) ok = ok && in.get(r.bank_tss[static_cast<std::size_t>(k)]);
  r.trial = trial;
  r.steps = steps;
  r.reward_pos = pos;
  r.reward_neg = neg;
  r.reward_zero = zero;
  return ok;
}

}  // namespace

std::uint64_t config_hash(const Config& config) { return core::fnv1a64(experiment::to_toml_values(config)); }

std::string encode_checkpoint(const RunState& s) {
  std::string out;
  encode_checkpoint(s, out);
  return out;
}

void encode_checkpoint(const RunState& s, std::string& bytes) {
  core::ByteWriter out(std::move(bytes));
  out.put_raw(std::string_view(kMagic, sizeof kMagic));
  out.put<std::uint32_t>(kCheckpointFormatVersion);
  learn::put_banks(out, s.world.layout);
  out.put<std::uint64_t>(config_hash(s.config));
  out.put<std::int64_t>(s.steps_done);
  for (std::uint64_t w : s.world_rng.state()) out.put(w);
  const std::size_t arena = out.begin_block();
  sim::save_arena(s.world.state, out);
  out.end_block(arena);
  out.put<std::uint32_t>(static_cast<std::uint32_t>(s.trials.size()));
  for (const TrialRecord& r : s.trials) put_record(out, r);
  const std::size_t block = out.begin_block();
  s.controller->save(out);
  out.end_block(block);
  out.put<std::uint64_t>(core::checksum64(out.bytes()));
  bytes = std::move(out.bytes());
}

std::string decode_checkpoint(std::string_view bytes, RunState& s) {
  if (bytes.size() < sizeof kMagic + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    return "not an autotelic checkpoint (bad magic number or too short)";
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  const std::string_view body = bytes.substr(0, bytes.size() - sizeof stored);
#ifndef AUTOTELIC_FUZZING  // fuzz builds skip the checksum so that the fuzzer reaches the parser behind it
  if (stored != core::checksum64(body)) return "checksum mismatch: the checkpoint is truncated or corrupted";
#endif
  core::ByteReader in(body, sizeof kMagic);
  std::uint32_t version = 0;
  if (!in.get(version)) return "truncated header";
  if (version != kCheckpointFormatVersion) {
    return "checkpoint format version " + std::to_string(version) + ", this build reads version " +
           std::to_string(kCheckpointFormatVersion);
  }
  core::BankLayout banks;
  if (!learn::get_banks(in, banks)) return "bad bank layout in the header";
  if (!core::same_banks(banks, s.world.layout)) {
    return "the checkpoint's banks (" + banks.describe() + ") are not the config's senses (" +
           s.world.layout.describe() + ")";
  }
  std::uint64_t hash = 0;
  if (!in.get(hash)) return "truncated header";
  if (hash != config_hash(s.config)) return "the checkpoint was made with another config than config.toml";
  std::int64_t steps = 0;
  std::uint32_t count = 0;
  std::array<std::uint64_t, 4> world{};
  bool ok = in.get(steps);
  for (auto& w : world) ok = ok && in.get(w);
  std::string_view arena;
  if (!ok || !in.get_bytes(arena, kMaxControllerBytes) || !in.get(count)) return "truncated header";
  if (steps < 0 || count > static_cast<std::uint32_t>(s.config.run.trials)) {
    return "implausible run position (steps " + std::to_string(steps) + ", trials " + std::to_string(count) +
           ")";
  }
  s.trials.clear();
  for (std::uint32_t i = 0; i < count; ++i) {
    TrialRecord r;
    if (!get_record(in, r)) return "truncated trial records";
    if (r.trial != static_cast<int>(i) + 1) return "trial records out of order";
    s.trials.push_back(r);
  }
  std::string_view controller;
  if (!in.get_bytes(controller, kMaxControllerBytes)) return "truncated controller state";
  core::ByteReader cin(controller);
  if (std::string e = s.controller->restore(cin); !e.empty()) return e;
  if (cin.remaining() != 0 || in.remaining() != 0) return "unexpected bytes after the state";
  s.steps_done = steps;
  core::ByteReader arena_in(arena);
  if (std::string e = sim::restore_arena(s.world.state, arena_in); !e.empty()) return e;
  if (arena_in.remaining() != 0) return "unexpected bytes after the arena state";
  s.world_rng.set_state(world);
  return "";
}

}  // namespace autotelic::io
