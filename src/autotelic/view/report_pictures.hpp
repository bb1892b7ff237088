#pragma once
// The report's pictures, as SVG or HTML text for the page (view/report.hpp):
//   Figure 2         the arena from above at a recorded step: the wall, the developing robot and its field of
//                    view, every body of the world, the leg body's path; a mobile robot where it was, its
//                    path and the places food was at
//   Figures 4 and 6  strips of four recorded steps: camera image, prediction and the signal's map, as PNG
//                    images inline (data URIs)
// Where things are in the arena is asked of sim (sim::make_arena) and of the recording; what a signal's map
// shows, of the signal (learn::Signal::map_info).

#include <string>
#include <string_view>
#include <vector>

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/recording.hpp"
#include "autotelic/io/run_folder.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::view {

/// The paper's Figures 4 and 6 show four consecutive steps.
inline constexpr int kStripRows = 4;
/// Image pixels per camera cell: a 40 x 10 image becomes 240 x 60 pixels.
inline constexpr int kImageScale = 6;

/// "seed K" for a run.
std::string seed_label(const io::RunFolder& run);

/// What the signal of `config` says of its map (kind and threshold); the default MapInfo for an unknown one.
learn::MapInfo map_info_of(const experiment::Config& config);

/// Figure 2: the arena of `config` from above at step `at_step` (from 0) of `trial`, or at the start of a
/// trial when `trial` is null (or does not hold the world's bodies): an <svg> element with id `id`.
std::string arena_svg(const experiment::Config& config, const experiment::TrialRecording* trial, int at_step,
                      const std::string& id);

/// The paper's phase of `trial`: "early phase" (to 35), "middle phase" (to 60), "late phase".
const char* phase_of(int trial);

/// The first of kStripRows consecutive steps of one leg worth showing: of the windows in which the leg body
/// is in view and a prediction existed at every step, the one with the leg body closest to the centre of
/// view (the earliest of equals); failing that, the middle of the trial.
int strip_start(const experiment::TrialRecording& trial);

/// What the columns of a strip show, for its caption.
std::string strip_legend(const experiment::Config& config);

/// Figures 4 and 6: the leg body's bearing over `trial` and a table of steps from..from+kStripRows-1 of it
/// (camera image, prediction, the signal's map, feedback), captioned `caption`, in a <figure> with id `id`.
/// `run` holds the recording `trial` belongs to.
std::string strip_html(const io::RunFolder& run, const experiment::TrialRecording& trial, int from,
                       const std::string& caption, const std::string& id);

/// `bytes` in base64 (RFC 4648, with '=' padding).
std::string base64(std::string_view bytes);

/// A PNG image of `width` x `height` RGB pixels (`rgb`, 3 bytes a pixel, rows top first) as a data: URI.
std::string png_data_uri(const std::vector<unsigned char>& rgb, int width, int height);

}  // namespace autotelic::view
