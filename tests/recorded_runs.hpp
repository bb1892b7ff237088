#pragma once
// Short recorded runs shared by the recording tests (the recording in memory and its file).

#include <string>

#include "autotelic/experiment/run.hpp"

namespace autotelic::testing_support {

/// A learner run of `trials` trials, seed 2, recording the trials `record` names.
inline experiment::Config short_run(const std::string& record, int trials = 3) {
  experiment::Config c;
  c.run.trials = trials;
  c.run.seed = 2;
  c.record.trials.text = record;
  return c;
}

/// A run of `c` to its end, with its recording and frames.
struct Ran : experiment::Run {
  explicit Ran(const experiment::Config& c) : Run(c) { run_to_end(state); }
};

}  // namespace autotelic::testing_support
