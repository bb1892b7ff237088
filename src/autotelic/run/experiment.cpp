#include "autotelic/run/experiment.hpp"

#include <numbers>
#include <utility>

#include "autotelic/core/rng.hpp"
#include "autotelic/run/learner.hpp"
#include "autotelic/run/tracker.hpp"
#include "autotelic/sim/arena.hpp"

namespace autotelic::run {
namespace {

class HandcodedController final : public Controller {
 public:
  explicit HandcodedController(const TrackerParams& p) : params_(p) {}
  void begin_leg() override {}
  int decide(const core::Image& s, StepInfo&) override { return tracker_level(params_, state_, s); }
  void save(core::ByteWriter& out) const override { out.put<std::uint8_t>(state_.last_seen_left ? 1 : 0); }
  std::string restore(core::ByteReader& in) override {
    std::uint8_t left = 0;
    if (!in.get(left) || left > 1) return "bad tracker state";
    state_.last_seen_left = left == 1;
    return "";
  }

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
  std::span<const float> prediction() const override { return learner_.p_prev; }
  std::span<const float> error_map() const override { return learner_.error_map; }
  std::string adopt_network(const learn::Srn& loaded) override {
    return run::adopt_network(learner_, loaded);
  }
  void save(core::ByteWriter& out) const override { save_learner(learner_, out); }
  std::string restore(core::ByteReader& in) override { return restore_learner(learner_, in); }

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

RunState start_run(const Config& config, const RunOptions& options) {
  RunState s;
  s.config = config;
  s.world = make_world(config, initial_heading_rad(config));
  s.controller = make_controller(config);
  s.trials.reserve(config.run.trials);
  s.frames.assign(options.frames, core::Image(config.camera.width, config.camera.height));
  s.recording = make_recording(config);
  return s;
}

bool run_trial(RunState& s, const RunOptions& options) {
  World& world = s.world;
  Controller& controller = *s.controller;
  TrialMeasures measures(core::deg_to_rad(0.5 * s.config.camera.fov_deg));
  const long long frames = static_cast<long long>(s.frames.size());
  int step_in_trial = 0;
  const int trial = static_cast<int>(s.trials.size()) + 1;
  TrialRecording* rec = begin_trial_recording(s.recording, trial);  // null when the trial is not recorded
  for (sim::Leg leg : {sim::Leg::kLeftward, sim::Leg::kRightward}) {
    sim::start_leg(world.arena, world.state, leg);
    controller.begin_leg();
    do {
      observe(world);  // step 1
      measures.add_view(sim::decoy_bearing_rad(world.state), decoy_in_view(world));
      if (s.steps_done < frames) s.frames[s.steps_done].data = world.frame.image.data;
      ++s.steps_done;
      if (rec) record_observation(*rec, world, controller.prediction());
      StepInfo info;
      const int level = controller.decide(world.frame.image, info);  // steps 2 to 8
      if (rec) record_decision(*rec, info, controller.error_map(), level);
      if (info.has_feedback) measures.add_feedback(info.r, info.tau);
      if (info.has_prediction) measures.add_tss(info.tss);
      act(world, level);  // step 9
      ++step_in_trial;
      if (options.on_step) {
        options.on_step({trial, s.config.run.trials, step_in_trial, &world.frame.image,
                         controller.error_map(), &info, level, &measures, s.trials});
      }
      if (options.after_step && options.after_step(s, step_in_trial)) return false;
    } while (!world.state.leg_done);  // step 10
  }
  s.trials.push_back(measures.finish(static_cast<int>(s.trials.size()) + 1));
  if (options.on_trial) options.on_trial(static_cast<int>(s.trials.size()), s.config.run.trials);
  return true;
}

RunResult run_experiment(const Config& config, const RunOptions& options) {
  RunState s = start_run(config, options);
  while (!run_finished(s)) run_trial(s, options);
  RunResult result;
  result.trials = std::move(s.trials);
  result.frames = std::move(s.frames);
  result.recording = std::move(s.recording);
  if (const learn::Srn* net = s.controller->network()) result.network = *net;
  return result;
}

}  // namespace autotelic::run
