#pragma once
// The PNG files of a run folder: frames/step-NNNNNN.png, the camera images of the first `run.frames` steps
// (kept in memory by experiment/frames.hpp), 8x enlarged; with several banks each picture holds every bank
// of S_t side by side (experiment::bank_picture: the sonar a ring beside the camera image).

#include <string>
#include <vector>

#include "autotelic/core/image.hpp"

namespace autotelic::io {

/// 40 x 10 becomes 320 x 80: a person can see it.
inline constexpr int kFrameScale = 8;

/// Writes `image` (values 0..1) as an 8-bit gray PNG, each cell `scale` x `scale` pixels, atomically.
/// Returns "" or an error naming the file.
std::string write_png(const std::string& path, const core::Image& image, int scale);

/// Writes frames[from .. upto) (steps from + 1 .. upto) to dir/frames/. Returns "" or an error.
std::string write_frames(const std::string& dir, const std::vector<core::Image>& frames, long long from,
                         long long upto);

}  // namespace autotelic::io
