#include "autotelic/experiment/recording.hpp"

#include <algorithm>

#include "autotelic/core/check.hpp"
#include "autotelic/experiment/step.hpp"

namespace autotelic::experiment {
namespace {

std::uint8_t to_u8(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

std::int8_t to_i8(float v) {
  const float x = std::clamp(v, -1.0f, 1.0f) * 127.0f;
  return static_cast<std::int8_t>(x < 0.0f ? x - 0.5f : x + 0.5f);
}

}  // namespace

Recording make_recording(const Config& config) {
  Recording rec;
  rec.width = config.camera.width;
  rec.height = config.camera.height;
  rec.layout = config.learning.banks;
  rec.mobile = has_drive_measures(config);
  for (const sim::BodyParams& b : config.world.bodies) {
    if (!b.enabled) continue;
    if (b.carries_legs) rec.leg_body = static_cast<int>(rec.body_names.size());
    rec.body_names.push_back(b.name);
  }
  std::vector<int> trials;
  const std::string error = parse_recorded_trials(config.record.trials.text, config.run.trials, trials);
  AUTOTELIC_ASSERT(error.empty());  // validate() checked record.trials
  // The longest a trial can be: both legs at their step limit, or, without a leg body, run.trial_steps.
  const int capacity = rec.leg_body >= 0 ? 2 * config.world.max_leg_steps : config.world.trial_steps;
  const std::size_t s_cells = static_cast<std::size_t>(capacity) * rec.s_cells();
  const std::size_t p_cells = static_cast<std::size_t>(capacity) * rec.p_cells();
  for (int t : trials) {
    TrialRecording& tr = rec.trials.emplace_back();
    tr.trial = t;
    tr.capacity = capacity;
    tr.bodies = static_cast<int>(rec.body_names.size());
    tr.leg_body = rec.leg_body;
    tr.s_cells = rec.s_cells();
    tr.p_cells = rec.p_cells();
    tr.mobile = rec.mobile;
    tr.step.assign(capacity, RecordedStep{});
    tr.pose.assign(static_cast<std::size_t>(capacity) * tr.bodies, RecordedPose{});
    tr.s.resize(s_cells);  // uninitialised: record_step writes every value of a step it keeps
    tr.p.resize(p_cells);
    tr.e.resize(p_cells);
  }
  return rec;
}

void record_step(TrialRecording& rec, const StepView& v) {
  // A trial ends after 2 * max_leg_steps steps at the latest (trial_steps without a leg body), which is
  // the capacity; the check keeps a release build safe should that ever change.
  AUTOTELIC_ASSERT(rec.steps < rec.capacity);
  if (rec.steps >= rec.capacity) return;
  const sim::World& world = *v.world;
  // S_t is every bank (the camera alone: its image); P_(t-1) and E_t are the predicted banks'.
  const std::span<const float> s = sim::sensed(world);
  AUTOTELIC_ASSERT(s.size() == static_cast<std::size_t>(rec.s_cells));
  const std::size_t ns = std::min(s.size(), static_cast<std::size_t>(rec.s_cells));
  const std::size_t n = static_cast<std::size_t>(rec.p_cells);
  const std::size_t s_at = static_cast<std::size_t>(rec.steps) * rec.s_cells;
  const std::size_t at = static_cast<std::size_t>(rec.steps) * n;
  RecordedStep& st = rec.step[rec.steps];
  st = RecordedStep{};
  st.leg = static_cast<std::uint8_t>(v.leg);
  st.flags = v.decoy_in_view ? RecordedStep::kDecoyInView : 0;
  st.level = static_cast<std::uint8_t>(v.level);
  st.heading_rad = static_cast<float>(world.state.heading_rad);
  st.x_m = static_cast<float>(world.state.robot_pos.x);
  st.y_m = static_cast<float>(world.state.robot_pos.y);
  st.energy = static_cast<float>(world.state.drives.energy);
  st.pain = static_cast<float>(world.state.drives.pain);
  st.restless = static_cast<float>(world.state.drives.restless);
  RecordedPose* pose = &rec.pose[static_cast<std::size_t>(rec.steps) * rec.bodies];
  for (int b = 0; b < rec.bodies; ++b) {
    const sim::Body& body = world.state.bodies[b];
    pose[b] = {static_cast<float>(body.pos.x),
               static_cast<float>(body.pos.y),
               static_cast<float>(body.heading_rad),
               static_cast<float>(sim::seen_bearing_rad(world, b)),
               static_cast<std::uint8_t>(sim::in_view(world, b) ? 1 : 0),
               static_cast<std::uint8_t>(body.present ? 1 : 0)};
  }
  const agent::StepInfo& info = *v.info;
  if (info.has_feedback) {
    st.flags |= RecordedStep::kHasFeedback;
    st.r = static_cast<std::int8_t>(info.r);
    st.tau = static_cast<float>(info.tau);
  }
  for (std::size_t i = 0; i < ns; ++i) rec.s[s_at + i] = to_u8(s[i]);
  // A leg's first step has no P_(t-1) and no map: zeros are kept.
  if (info.has_prediction) st.flags |= RecordedStep::kHasPrediction;
  if (info.has_prediction && v.prediction.size() == n) {
    for (std::size_t i = 0; i < n; ++i) rec.p[at + i] = to_u8(v.prediction[i]);
  } else {
    std::fill_n(rec.p.begin() + static_cast<std::ptrdiff_t>(at), n, std::uint8_t{0});
  }
  if (info.has_prediction && v.map.size() == n) {
    for (std::size_t i = 0; i < n; ++i) rec.e[at + i] = to_i8(v.map[i]);
  } else {
    std::fill_n(rec.e.begin() + static_cast<std::ptrdiff_t>(at), n, std::int8_t{0});
  }
  if (info.centroid.present) {
    st.flags |= RecordedStep::kHasCentroid;
    st.centroid_col = static_cast<float>(info.centroid.col);
    st.centroid_row = static_cast<float>(info.centroid.row);
  }
  ++rec.steps;
}

void Recorder::on_leg_start(const RunState& state, sim::Leg leg) {
  if (leg != sim::Leg::kLeftward) return;  // a trial starts with its leftward leg
  current_ = nullptr;
  const int trial = current_trial(state);
  for (TrialRecording& tr : recording_.trials) {
    if (tr.trial == trial) {
      tr.steps = 0;
      current_ = &tr;
    }
  }
}

int recorded_done(const Recording& recording, int trials_done) {
  int n = 0;
  for (const TrialRecording& t : recording.trials) n += t.trial <= trials_done;
  return n;
}

std::string check_recorded_banks(const Recording& recorded, const core::BankLayout& config_banks) {
  if (core::same_banks(recorded.layout, config_banks)) return "";
  return "the recorded banks are " + recorded.layout.describe() + ", but the config's are " +
         config_banks.describe();
}

std::string restore_recording(Recording& into, const Recording& from) {
  if (std::string e = check_recorded_banks(from, into.layout); !e.empty()) return e;
  if (from.width != into.width || from.height != into.height) return "recorded images are of another size";
  if (from.body_names != into.body_names) return "recorded bodies are not the config's";
  if (from.mobile != into.mobile) return "the recording's robot is not the config's (mobile or with drives)";
  const std::size_t ns = static_cast<std::size_t>(into.s_cells());
  const std::size_t n = static_cast<std::size_t>(into.p_cells());
  for (const TrialRecording& f : from.trials) {
    TrialRecording* t = nullptr;
    for (TrialRecording& c : into.trials) t = c.trial == f.trial ? &c : t;
    if (t == nullptr) return "trial " + std::to_string(f.trial) + " is not one record.trials names";
    if (f.steps > t->capacity)
      return "trial " + std::to_string(f.trial) + " has more steps than a trial can have";
    t->steps = f.steps;
    std::copy_n(f.step.begin(), f.steps, t->step.begin());
    std::copy_n(f.pose.begin(), static_cast<std::size_t>(f.steps) * f.bodies, t->pose.begin());
    std::copy_n(f.s.begin(), f.steps * ns, t->s.begin());
    std::copy_n(f.p.begin(), f.steps * n, t->p.begin());
    std::copy_n(f.e.begin(), f.steps * n, t->e.begin());
  }
  return "";
}

}  // namespace autotelic::experiment
