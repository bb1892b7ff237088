#pragma once
// Checkpoints: a run's state at a trial boundary, enough to go on as if it had never stopped.
//
// Layout, little-endian: magic "ATLCKPT\n" (8 bytes), u32 format version, the banks of S
// (learn::put_banks: names, shapes, predicted), the resolved config's key values (u32 count, then each key's
// name and value as TOML, u64 length and bytes each, in experiment::key_values' order: a checkpoint only
// resumes the run it came from, compared key by key), i64 steps done, the world stream's four state words,
// the arena's state (u64 length, bytes: sim::save_arena, the developing robot's pose and drives, every body's
// pose and memory), u32 trial count and that many trial records (experiment/trial_columns.hpp's groups, in
// io/checkpoint.cpp's kRecordGroups order, then for a run whose trials.csv has them the groups of
// kRunRecordGroups: PPO's for a learner with ppo_columns), the controller's state (u64 length, bytes: for
// the learner a whole network file, the motor stream, the signal's state, then its learner's own: none for
// crbp, the actor-critic's traces and reward scale), then a u64 core::checksum64 of every byte before it. At
// a trial boundary the leg body is put back and the learner forgets its previous step (docs/model.md); the
// other bodies go on where they were, so the arena is kept whole.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/experiment/step.hpp"

namespace autotelic::io {

/// The checkpoint format. 3: the world stream, the arena and the signal's state; 4: interest_mean;
/// 5: value_mean, td_error_mean; 6: the banks of S (after the version) and each trial's tss per bank;
/// 7: the heading only in the arena's state, which gains the robot's position and drives, the trial and
/// food timers; each trial record gains the drives' measures and a mixed signal's parts; 8: the config's key
/// values in place of format 7's u64 hash of experiment::to_toml_values (format 7 is still read).
inline constexpr unsigned kCheckpointFormatVersion = 8;

/// The oldest format decode_checkpoint reads.
inline constexpr unsigned kOldestCheckpointFormatVersion = 7;

/// The checkpoint bytes of `state` (at a trial boundary).
std::string encode_checkpoint(const experiment::RunState& state);

/// The same into `bytes`, reusing its capacity.
void encode_checkpoint(const experiment::RunState& state, std::string& bytes);

/// Restores `bytes` into `state`, freshly made by start_run from the same config. On failure returns what is
/// wrong (never crashes) and leaves `state` unusable. The config must be the checkpoint's, key by key
/// (config_differences). `written_keys`, when given, names the keys the config file holds (config_toml_keys,
/// io/run_folder.hpp): a key the checkpoint does not know and the file does not name is at its default, no
/// difference (both were made by a build before the key existed); without it every key counts as written.
std::string decode_checkpoint(std::string_view bytes, experiment::RunState& state,
                              const std::vector<std::string>* written_keys = nullptr);

/// "" when the key values `recorded` (a checkpoint's) are those of `config`; else one "KEY: A in the
/// checkpoint, B in config.toml" per differing key, joined by "; ". A key of `config` that `recorded` lacks
/// differs unless its value is its default (experiment::list_keys) or `written_keys` (when given) does not
/// name it; a recorded key that `config` lacks differs.
std::string config_differences(const std::vector<std::pair<std::string, std::string>>& recorded,
                               const experiment::Config& config,
                               const std::vector<std::string>* written_keys = nullptr);

/// The hash that tied a format 7 checkpoint to its config: FNV-1a of experiment::to_toml_values.
std::uint64_t config_hash(const experiment::Config& config);

/// The same over only the keys `written_keys` names, as a build that knew only those keys hashed it.
std::uint64_t config_hash(const experiment::Config& config, const std::vector<std::string>& written_keys);

/// experiment::to_toml_values' text of the keys of `values` (key_values' pairs, in its order): to_toml_values
/// itself for every key of a config.
std::string toml_values_text(const std::vector<std::pair<std::string, std::string>>& values);

}  // namespace autotelic::io
