#include "autotelic/run/experiment.hpp"

#include <numbers>

#include "autotelic/core/rng.hpp"
#include "autotelic/run/learner.hpp"
#include "autotelic/run/tracker.hpp"
#include "autotelic/run/world.hpp"
#include "autotelic/sim/arena.hpp"

namespace autotelic::run {
namespace {

class HandcodedController final : public Controller {
 public:
  explicit HandcodedController(const TrackerParams& p) : params_(p) {}
  void begin_leg() override {}
  int decide(const core::Image& s, StepInfo&) override { return tracker_level(params_, state_, s); }

 private:
  TrackerParams params_;
  TrackerState state_;
};

class LearnerController final : public Controller {
 public:
  explicit LearnerController(const Config& c) : learner_(make_learner(c)) {}
  void begin_leg() override { begin_leg_learner(learner_); }
  int decide(const core::Image& s, StepInfo& info) override { return learner_step(learner_, s, info); }
  const learn::Srn* network() const override { return &learner_.net; }

 private:
  Learner learner_;
};

}  // namespace

std::unique_ptr<Controller> make_controller(const Config& config) {
  if (config.run.controller == "handcoded") return std::make_unique<HandcodedController>(config.tracker);
  return std::make_unique<LearnerController>(config);
}

double initial_heading_rad(const Config& config) {
  if (!config.run.random_heading) return core::deg_to_rad(config.run.initial_heading_deg);
  core::Rng world(config.run.seed, core::Stream::kWorld);
  return world.uniform(0.0, 2.0 * std::numbers::pi);
}

RunResult run_experiment(const Config& config, const RunOptions& options) {
  RunResult result;
  result.trials.reserve(config.run.trials);
  result.frames.assign(options.frames, core::Image(config.camera.width, config.camera.height));
  World world = make_world(config, initial_heading_rad(config));
  std::unique_ptr<Controller> controller = make_controller(config);
  const double half_fov = core::deg_to_rad(0.5 * config.camera.fov_deg);
  long long step_count = 0;

  for (int trial = 1; trial <= config.run.trials; ++trial) {
    TrialMeasures measures(half_fov);
    for (sim::Leg leg : {sim::Leg::kLeftward, sim::Leg::kRightward}) {
      sim::start_leg(world.arena, world.state, leg);
      controller->begin_leg();
      do {
        observe(world);  // step 1
        measures.add_view(sim::decoy_bearing_rad(world.state), decoy_in_view(world));
        if (step_count < options.frames) result.frames[step_count].data = world.frame.image.data;
        ++step_count;
        StepInfo info;
        const int level = controller->decide(world.frame.image, info);  // steps 2 to 8
        if (info.has_feedback) measures.add_feedback(info.r, info.tau);
        if (info.has_prediction) measures.add_tss(info.tss);
        act(world, level);  // step 9
      } while (!world.state.leg_done);  // step 10
    }
    result.trials.push_back(measures.finish(trial));
    if (options.on_trial) options.on_trial(trial, config.run.trials);
  }
  if (const learn::Srn* net = controller->network()) result.network = *net;
  return result;
}

}  // namespace autotelic::run
