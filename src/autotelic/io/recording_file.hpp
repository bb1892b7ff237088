#pragma once
// recording.bin: the recorded trials of a run (experiment/recording.hpp) on disk.
//
// Layout, little-endian:
//   magic "ATLREC\r\n" (8 bytes), u32 format version (2, 3 or 4), u32 width, u32 height,
//   in versions 3 and 4: the banks of S and P as learn::put_banks writes them (u32 count; per bank a
//   u32-length name, i32 width, i32 height, u8 predicted; in version 4 the count is 0 for the camera alone);
//   u32 number of bodies, per body its name (u32 length, bytes); i32 the leg body's index (-1: none);
//   u32 number of trials; per trial: u32 trial number, u32 step count, then per step:
//     u8 leg (0 leftward, 1 rightward), u8 flags (RecordedStep::kHas*), i8 r, u8 motor level,
//     f32 tau, f32 centroid column, f32 centroid row (cells), f32 heading (rad),
//     in version 4 only: the robot's f32 x (m), f32 y (m), f32 energy, f32 pain, f32 restlessness,
//     per body: f32 x (m), f32 y (m), f32 heading (rad), f32 bearing (rad), u8 in view,
//     in version 4 only: u8 present,
//     u8[S] S_t as round(255 v), u8[P] P_(t-1) as round(255 v), i8[P] E_t as round(127 e) (values clamped
//     to [0, 1] and [-1, 1]), where S and P are width * height in version 2 (and 4 without banks) and the
//     banks' s_size and p_size in version 3 (and 4 with banks);
//   last a u64 FNV-1a checksum of every byte before it.
// A recording of the camera alone (Recording::layout empty, the paper's) is written as version 2, byte for
// byte what earlier builds wrote; one of several banks (docs/how-to/senses.md) as version 3; one of a run
// with drives (Recording::mobile, docs/how-to/drives.md) as version 4, banks or not. All three are read.
// Version 1 (before the world was a list of bodies) kept the moving decoy's pose only; it is refused with a
// message saying so.

#include <string>
#include <string_view>

#include "autotelic/experiment/recording.hpp"

namespace autotelic::io {

inline constexpr unsigned kRecordingFormatVersion = 2;  // 2: every body's pose, the bodies' names
/// The version written for a recording of several banks: version 2 with the banks after the image size, and
/// S_t, P_(t-1) and E_t of every bank.
inline constexpr unsigned kRecordingFormatBanks = 3;
/// The version written for a run with drives (Recording::mobile): version 3 (its bank count 0 for the camera
/// alone) with the robot's position and drives in every step and each body's present flag.
inline constexpr unsigned kRecordingFormatMobile = 4;

/// recording.bin's bytes.
std::string encode_recording(const experiment::Recording& recording);

/// Reads recording.bin's bytes; on failure returns false and says why in `error` (never crashes).
bool decode_recording(std::string_view bytes, experiment::Recording& recording, std::string& error);

/// Writes recording.bin to `path` atomically (io/atomic_file.hpp), streamed through a small buffer rather
/// than a copy of the file in memory. Returns "" or an error naming the file.
std::string write_recording_file(const std::string& path, const experiment::Recording& recording);

/// Reads and decodes `path`. Returns "" or an error naming the file.
std::string read_recording_file(const std::string& path, experiment::Recording& recording);

}  // namespace autotelic::io
