#pragma once
// Checkpoints: a run's state at a trial boundary, enough to go on as if it had never stopped.
//
// Layout, little-endian: magic "ATLCKPT\n" (8 bytes), u32 format version, the banks of S
// (learn::put_banks: names, shapes, predicted), u64 FNV-1a hash of the resolved
// config's values (experiment::to_toml_values: a checkpoint only resumes the run it came from, whatever the
// keys' comments say), i64 steps done, the world stream's four state words, the arena's state (u64
// length, bytes: sim::save_arena, the developing robot's pose and drives, every body's pose and memory), u32
// trial count and that many trial records (experiment/trial_columns.hpp's groups, in io/checkpoint.cpp's
// kRecordGroups order), the controller's state (u64 length, bytes: for the learner a whole
// network file, the motor stream, the signal's state and the actor-critic's traces and reward scale), then a
// u64 core::checksum64 of every byte before it. At a trial boundary the leg body is put back and the learner
// forgets its previous step (docs/model.md); the other bodies go on where they were, so the arena is kept
// whole.

#include <string>
#include <string_view>

#include "autotelic/experiment/step.hpp"

namespace autotelic::io {

/// The checkpoint format. 3: the world stream, the arena and the signal's state; 4: interest_mean;
/// 5: value_mean, td_error_mean; 6: the banks of S (after the version) and each trial's tss per bank;
/// 7: the heading only in the arena's state, which gains the robot's position and drives, the trial and
/// food timers; each trial record gains the drives' measures and a mixed signal's parts.
inline constexpr unsigned kCheckpointFormatVersion = 7;

/// The checkpoint bytes of `state` (at a trial boundary).
std::string encode_checkpoint(const experiment::RunState& state);

/// The same into `bytes`, reusing its capacity.
void encode_checkpoint(const experiment::RunState& state, std::string& bytes);

/// Restores `bytes` into `state`, freshly made by start_run from the same config. On failure returns what is
/// wrong (never crashes) and leaves `state` unusable.
std::string decode_checkpoint(std::string_view bytes, experiment::RunState& state);

/// The hash that ties a checkpoint to its config.
std::uint64_t config_hash(const experiment::Config& config);

}  // namespace autotelic::io
