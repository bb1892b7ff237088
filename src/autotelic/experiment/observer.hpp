#pragma once
// What watches a run: observers called by experiment::step (step.hpp) at the named points listed there.

#include <span>

#include "autotelic/agent/controller.hpp"
#include "autotelic/sim/world.hpp"

namespace autotelic::experiment {

struct TrialRecord;  // measures.hpp
struct RunState;

/// One step as observers see it; the spans and pointers are valid during the call only.
struct StepView {
  int trial = 0;          ///< trial number, from 1
  int step_in_trial = 0;  ///< from 1
  sim::Leg leg = sim::Leg::kLeftward;
  const sim::World* world = nullptr;      ///< as S_t saw it: world->frame.image is S_t
  const agent::StepInfo* info = nullptr;  ///< r, tau, whether P_(t-1) existed, the map's centroid
  std::span<const float> prediction;      ///< P_(t-1); empty when there was none
  std::span<const float> map;             ///< E_t (the signal's map) when info->has_prediction; else empty
  int level = 0;                          ///< motor level step 9 is about to perform
  double decoy_bearing_rad = 0.0;  ///< the leg body's bearing from the heading (sim::seen_decoy_bearing_rad)
  bool decoy_in_view = false;      ///< any part of it in S_t
};

/// Watches a run at the named points (see the top of this file). Never changes the run.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_leg_start(const RunState&, sim::Leg) {}
  virtual void on_step(const RunState&, const StepView&) {}
  /// Fills this observer's columns of the finished trial's row (trial and steps are set).
  virtual void on_trial_end(const RunState&, TrialRecord&) {}
  /// The row is the last of RunState::trials.
  virtual void on_trial_done(const RunState&) {}
};

}  // namespace autotelic::experiment
