#include "autotelic/experiment/step.hpp"

#include <algorithm>
#include <numbers>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/check.hpp"
#include "autotelic/experiment/controllers.hpp"

namespace autotelic::experiment {

std::unique_ptr<agent::Controller> make_controller(const Config& config) {
  const ControllerEntry* entry = find_controller(config.run.controller);
  AUTOTELIC_ASSERT(entry != nullptr);  // validate() refused any other name
  return entry->make(config);
}

double initial_heading_rad(const Config& config, core::Rng& world) {
  if (!config.run.random_heading) return core::deg_to_rad(config.run.initial_heading_deg);
  return world.uniform(0.0, 2.0 * std::numbers::pi);
}

bool has_ppo_measures(const Config& config) {
  const agent::LearnerEntry* learner = agent::find_learner(config.learning.learner);
  return controller_learns(config.run.controller) && learner != nullptr && learner->ppo_columns;
}

RunState start_run(const Config& config) {
  RunState s;
  s.config = config;
  s.world_rng = core::Rng(config.run.seed, core::Stream::kWorld);
  s.world =
      sim::make_world(config.world, config.camera, config.senses, initial_heading_rad(config, s.world_rng));
  s.controller = make_controller(config);
  const int own_tss = sim::camera_alone(config.senses) ? 0 : s.world.layout.predicted_count();
  s.measures = std::make_unique<TrialMeasures>(core::deg_to_rad(0.5 * config.camera.fov_deg), own_tss,
                                               has_ppo_measures(config));
  s.attention = std::make_unique<BodyAttention>();
  // Rows for the whole run at once when it is of a usual length (a longer one grows at trial ends, never in
  // a step).
  s.trials.reserve(std::min(config.run.trials, 100000));
  s.observers.push_back(s.measures.get());
  s.observers.push_back(s.attention.get());
  if (has_drive_measures(config)) {
    s.drives = std::make_unique<DriveMeasures>();
    s.observers.push_back(s.drives.get());
  }
  return s;
}

void DriveMeasures::on_trial_end(const RunState& s, TrialRecord& row) {
  const sim::RobotTotals& end = s.world.state.totals;
  row.has_drives = true;
  const double n = steps_ > 0 ? static_cast<double>(steps_) : 1.0;
  row.energy_mean = energy_sum_ / n;
  row.energy_min = steps_ > 0 ? energy_min_ : s.world.state.drives.energy;
  row.starving = starving_ / n;
  row.bumps = static_cast<int>(end.bumps - start_.bumps);
  row.meals = static_cast<int>(end.meals - start_.meals);
  row.distance_m = end.distance_m - start_.distance_m;
  row.restless_mean = restless_sum_ / n;
  *this = DriveMeasures();
}

namespace {

void start_leg(RunState& s, sim::Leg leg) {
  sim::start_leg(s.world.arena, s.world.state, leg);
  s.controller->begin_leg();
  for (Observer* o : s.observers) o->on_leg_start(s, leg);
}

// Step 1: S_t from the world, and E_(t-1) from the controller for the `error` sense.
void observe_now(RunState& s) {
  sim::observe(s.world, s.world_rng);
  if (s.world.error_bank >= 0) sim::fill_error_bank(s.world, s.controller->last_error());
}

void end_trial(RunState& s) {
  TrialRecord row;
  row.trial = current_trial(s);
  row.steps = s.step_in_trial;
  for (Observer* o : s.observers) o->on_trial_end(s, row);
  s.trials.push_back(row);
  s.in_trial = false;
  for (Observer* o : s.observers) o->on_trial_done(s);
}

}  // namespace

Boundary step(RunState& s) {
  sim::World& world = s.world;
  if (!s.in_trial) {
    s.in_trial = true;
    s.step_in_trial = 0;
    sim::start_trial(world.arena, world.state, current_trial(s));  // who is there
    s.controller->begin_trial();
    start_leg(s, sim::Leg::kLeftward);
  }
  if (!s.observed) observe_now(s);  // step 1 (unless observe_ahead did it)
  s.observed = false;
  const double bearing_rad = sim::seen_decoy_bearing_rad(world);  // the camera computed it
  const bool in_view = sim::decoy_in_view(world);
  const double half_fov_rad = core::deg_to_rad(0.5 * s.config.camera.fov_deg);
  agent::StepInfo info;
  const agent::Percept percept(world.frame.image, sim::sensed(world),
                               step_score(bearing_rad, in_view, half_fov_rad), world.state.drives.wellbeing);
  const int level = s.controller->decide(percept, info);  // steps 2 to 8
  ++s.steps_done;
  ++s.step_in_trial;
  StepView view;
  view.trial = current_trial(s);
  view.step_in_trial = s.step_in_trial;
  view.leg = world.state.leg;
  view.world = &world;
  view.info = &info;
  view.prediction = s.controller->prediction_used();
  if (info.has_prediction) view.map = s.controller->error_map();
  view.level = level;
  view.decoy_bearing_rad = bearing_rad;
  view.decoy_in_view = in_view;
  for (Observer* o : s.observers) o->on_step(s, view);
  sim::act(world, level, info.drive_level, s.world_rng);  // step 9
  if (!world.state.leg_done) return Boundary::kNone;      // step 10
  // The paper's trial is two legs of its leg body; without one, a trial is one leg of trial_steps.
  if (world.state.leg == sim::Leg::kLeftward && world.state.leg_body >= 0) {
    start_leg(s, sim::Leg::kRightward);
    return Boundary::kLegEnd;
  }
  end_trial(s);
  return Boundary::kTrialEnd;
}

void observe_ahead(RunState& s) {
  AUTOTELIC_ASSERT(s.in_trial && !s.observed);
  observe_now(s);
  s.observed = true;
}

void run_trial(RunState& s) {
  while (step(s) != Boundary::kTrialEnd) {
  }
}

void run_to_end(RunState& s) {
  while (!run_finished(s)) run_trial(s);
}

}  // namespace autotelic::experiment
