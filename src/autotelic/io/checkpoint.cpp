#include "autotelic/io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <span>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/trial_columns.hpp"
#include "autotelic/learn/network_codec.hpp"

namespace autotelic::io {
using experiment::Config;
using experiment::RunState;
using experiment::TrialRecord;
namespace {

constexpr char kMagic[8] = {'A', 'T', 'L', 'C', 'K', 'P', 'T', '\n'};
constexpr std::size_t kMaxControllerBytes = std::size_t{1} << 31;

// A trial record's layout: its groups in this order, each column an i32 or an f64; a group only some
// trials have is led by its flag (u8 0 or 1, its columns after it whatever the flag), a group per item by
// its count (i32, at most its max_items) and that many items of its columns. Format 7 added the drives and a
// mix's parts after format 6's record.
constexpr const experiment::TrialColumnGroup* kRecordGroups[] = {
    &experiment::kViewGroup,  &experiment::kTauGroup,    &experiment::kInterestGroup,
    &experiment::kValueGroup, &experiment::kRewardGroup, &experiment::kBodyGroup,
    &experiment::kBankGroup,  &experiment::kDriveGroup,  &experiment::kPartGroup,
};
void put_record(core::ByteWriter& out, const TrialRecord& r) {
  for (const experiment::TrialColumnGroup* g : kRecordGroups) {
    if (g->flag) out.put<std::uint8_t>(r.*g->flag ? 1 : 0);
    if (g->count) out.put<std::int32_t>(r.*g->count);
    const int items = g->count ? r.*g->count : 1;
    for (int item = 0; item < items; ++item) {
      for (const experiment::TrialColumn& c : g->columns) {
        if (c.kind == experiment::ColumnKind::kInt)
          out.put<std::int32_t>(static_cast<std::int32_t>(c.get(r, item)));
        else
          out.put(c.get(r, item));
      }
    }
  }
}

bool get_record(core::ByteReader& in, TrialRecord& r) {
  for (const experiment::TrialColumnGroup* g : kRecordGroups) {
    if (g->flag) {
      std::uint8_t flag = 0;
      if (!in.get(flag) || flag > 1) return false;
      r.*g->flag = flag == 1;
    }
    int items = 1;
    if (g->count) {
      std::int32_t count = 0;
      if (!in.get(count) || count < 0 || count > g->max_items) return false;
      items = r.*g->count = count;
    }
    for (int item = 0; item < items; ++item) {
      for (const experiment::TrialColumn& c : g->columns) {
        if (c.kind == experiment::ColumnKind::kReal) {
          if (!in.get(c.real_at(r, item))) return false;
          continue;
        }
        std::int32_t v = 0;
        if (!in.get(v)) return false;
        c.int_at(r, item) = v;
      }
    }
  }
  return true;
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
