#pragma once
// A run in memory with the observers every run has: its recording (record.trials) and its frames
// (run.frames). The session (io/session.hpp), the tests and the Python bindings hold runs this way and drive
// them through experiment::step / run_trial / run_to_end on `state`.

#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/frames.hpp"
#include "autotelic/experiment/recording.hpp"
#include "autotelic/experiment/step.hpp"

namespace autotelic::experiment {

/// RunState plus its recorder and frame keeper, already in state.observers. The observers hold references
/// into the run, so it stays where it was made (make it with std::make_unique to pass it around).
struct Run {
  explicit Run(const Config& config);
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  RunState state;
  Recording recording;
  Recorder recorder;
  FrameKeeper frames;
};

}  // namespace autotelic::experiment
