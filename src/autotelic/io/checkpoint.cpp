#include "autotelic/io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iterator>
#include <map>
#include <span>
#include <string_view>

#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/trial_columns.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/learn/network_codec.hpp"

namespace autotelic::io {
using experiment::Config;
using experiment::RunState;
using experiment::TrialRecord;
namespace {

constexpr char kMagic[8] = {'A', 'T', 'L', 'C', 'K', 'P', 'T', '\n'};
constexpr std::size_t kMaxControllerBytes = std::size_t{1} << 31;
constexpr std::uint32_t kMaxKeys = 1u << 16;
constexpr std::size_t kMaxKeyBytes = std::size_t{1} << 20;
using KeyValues = std::vector<std::pair<std::string, std::string>>;

// A trial record's layout: its groups in this order, each column an i32 or an f64; a group only some
// trials have is led by its flag (u8 0 or 1, its columns after it whatever the flag), a group per item by
// its count (i32, at most its max_items) and that many items of its columns. Format 7 added the drives and a
// mix's parts after format 6's record.
constexpr const experiment::TrialColumnGroup* kRecordGroups[] = {
    &experiment::kViewGroup,  &experiment::kTauGroup,    &experiment::kInterestGroup,
    &experiment::kValueGroup, &experiment::kRewardGroup, &experiment::kBodyGroup,
    &experiment::kBankGroup,  &experiment::kDriveGroup,  &experiment::kPartGroup,
};
// Groups only the runs whose trials.csv has them keep (trial_column_set of the run's config, which the
// checkpoint's key values tie it to): after kRecordGroups, laid out as those are. A run without them has the
// record it had before they existed, byte for byte.
constexpr const experiment::TrialColumnGroup* kRunRecordGroups[] = {&experiment::kPpoGroup};

// The groups of a record of a run with trials.csv columns `set`, in the checkpoint's order.
std::vector<const experiment::TrialColumnGroup*> record_groups(const experiment::TrialColumnSet& set) {
  std::vector<const experiment::TrialColumnGroup*> groups(std::begin(kRecordGroups), std::end(kRecordGroups));
  for (const experiment::TrialColumnGroup* g : kRunRecordGroups) {
    if (g->repeats(set) > 0) groups.push_back(g);
  }
  return groups;
}

void put_record(core::ByteWriter& out, const TrialRecord& r,
                std::span<const experiment::TrialColumnGroup* const> groups) {
  for (const experiment::TrialColumnGroup* g : groups) {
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

bool get_record(core::ByteReader& in, TrialRecord& r,
                std::span<const experiment::TrialColumnGroup* const> groups) {
  for (const experiment::TrialColumnGroup* g : groups) {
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

// A TOML basic string, as experiment::to_toml writes one.
std::string quoted(std::string_view text) {
  std::string s = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') s += '\\';
    s += ch;
  }
  return s + "\"";
}

bool names(const std::vector<std::string>& keys, const std::string& key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// Format 7's tie: the hash of to_toml_values over the keys the config file names (all of them when the file
// names every key this build knows, as a file and a checkpoint written by this build do).
std::string check_format7_hash(core::ByteReader& in, const Config& config,
                               const std::vector<std::string>* written_keys) {
  std::uint64_t hash = 0;
  if (!in.get(hash)) return "truncated header";
  const std::uint64_t expected = written_keys ? config_hash(config, *written_keys) : config_hash(config);
  if (hash != expected) {
    return "the checkpoint was made with another config than config.toml (format 7 records only a hash of "
           "the config, not which key differs)";
  }
  return "";
}

std::string check_key_values(core::ByteReader& in, const Config& config,
                             const std::vector<std::string>* written_keys) {
  std::uint32_t count = 0;
  if (!in.get(count) || count > kMaxKeys) return "truncated or implausible config key values";
  KeyValues recorded;
  recorded.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    std::string_view key, value;
    if (!in.get_bytes(key, kMaxKeyBytes) || !in.get_bytes(value, kMaxKeyBytes)) {
      return "truncated config key values";
    }
    recorded.emplace_back(std::string(key), std::string(value));
  }
  if (std::string d = config_differences(recorded, config, written_keys); !d.empty()) {
    return "the checkpoint was made with another config than config.toml: " + d;
  }
  return "";
}

}  // namespace

std::uint64_t config_hash(const Config& config) { return core::fnv1a64(experiment::to_toml_values(config)); }

std::uint64_t config_hash(const Config& config, const std::vector<std::string>& written_keys) {
  KeyValues kept;
  for (auto& kv : experiment::key_values(config)) {
    if (names(written_keys, kv.first)) kept.push_back(std::move(kv));
  }
  return core::fnv1a64(toml_values_text(kept));
}

std::string toml_values_text(const KeyValues& values) {
  // The layout of experiment::to_toml_values: keys outside every table first, a [table] line before a
  // table's first key, each body as a [[body]] led by its name.
  std::string out, table;
  for (const auto& [name, value] : values) {
    std::size_t dot = name.find('.');
    if (dot == std::string::npos) {
      out.append(name).append(" = ").append(value).append("\n");
      continue;
    }
    const std::string top = name.substr(0, dot);
    if (top == "body") {
      const std::size_t second = name.find('.', dot + 1);
      const std::string body = name.substr(dot + 1, second - dot - 1);
      if ("body." + body != table) {
        table = "body." + body;
        out.append("\n[[body]]\nname = ").append(quoted(body)).append("\n");
      }
      dot = second;
    } else if (top != table) {
      if (!table.empty()) out += '\n';
      out.append("[").append(top).append("]\n");
      table = top;
    }
    out.append(name, dot + 1).append(" = ").append(value).append("\n");
  }
  return out;
}

std::string config_differences(const KeyValues& recorded, const Config& config,
                               const std::vector<std::string>* written_keys) {
  const KeyValues now = experiment::key_values(config);
  std::map<std::string_view, std::string_view> was;
  for (const auto& [key, value] : recorded) was.emplace(key, value);
  std::map<std::string, std::string> defaults;
  for (experiment::KeyInfo& k : experiment::list_keys()) defaults.emplace(k.name, std::move(k.default_value));
  std::string out;
  auto differ = [&out](std::string_view key, std::string_view before, std::string_view after) {
    out += (out.empty() ? "" : "; ") + std::string(key) + ": " + std::string(before) +
           " in the checkpoint, " + std::string(after) + " in config.toml";
  };
  for (const auto& [key, value] : now) {
    if (const auto it = was.find(key); it != was.end()) {
      if (it->second != value) differ(key, it->second, value);
      was.erase(it);
      continue;
    }
    // A key newer than the checkpoint: no difference while it is at its default.
    if (written_keys && !names(*written_keys, key)) continue;
    if (const auto d = defaults.find(key); d != defaults.end() && d->second == value) continue;
    differ(key, "absent", value);
  }
  for (const auto& [key, value] : was) differ(key, value, "no such key");
  return out;
}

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
  const KeyValues values = experiment::key_values(s.config);
  out.put<std::uint32_t>(static_cast<std::uint32_t>(values.size()));
  for (const auto& [key, value] : values) {
    out.put_bytes(key);
    out.put_bytes(value);
  }
  out.put<std::int64_t>(s.steps_done);
  for (std::uint64_t w : s.world_rng.state()) out.put(w);
  const std::size_t arena = out.begin_block();
  sim::save_arena(s.world.state, out);
  out.end_block(arena);
  out.put<std::uint32_t>(static_cast<std::uint32_t>(s.trials.size()));
  const auto groups = record_groups(trial_column_set(s.config));
  for (const TrialRecord& r : s.trials) put_record(out, r, groups);
  const std::size_t block = out.begin_block();
  s.controller->save(out);
  out.end_block(block);
  out.put<std::uint64_t>(core::checksum64(out.bytes()));
  bytes = std::move(out.bytes());
}

std::string decode_checkpoint(std::string_view bytes, RunState& s,
                              const std::vector<std::string>* written_keys) {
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
  if (version < kOldestCheckpointFormatVersion || version > kCheckpointFormatVersion) {
    return "checkpoint format version " + std::to_string(version) + ", this build reads versions " +
           std::to_string(kOldestCheckpointFormatVersion) + " to " + std::to_string(kCheckpointFormatVersion);
  }
  core::BankLayout banks;
  if (!learn::get_banks(in, banks)) return "bad bank layout in the header";
  if (!core::same_banks(banks, s.world.layout)) {
    return "the checkpoint's banks (" + banks.describe() + ") are not the config's senses (" +
           s.world.layout.describe() + ")";
  }
  const std::string tie = version == 7 ? check_format7_hash(in, s.config, written_keys)
                                       : check_key_values(in, s.config, written_keys);
  if (!tie.empty()) return tie;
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
  const auto groups = record_groups(trial_column_set(s.config));
  for (std::uint32_t i = 0; i < count; ++i) {
    TrialRecord r;
    if (!get_record(in, r, groups)) return "truncated trial records";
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
