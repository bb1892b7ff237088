#pragma once
// A task whose reward comes two steps after the action that earns it (the learners' tests: a learner with
// returns learns it, CRBP does not), and the still images it is played on.

#include <span>
#include <string>
#include <string_view>

#include "autotelic/agent/learner.hpp"
#include "autotelic/core/image.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::testing_support {

inline constexpr int kRight = 5;  // a level of 5 or more turns right: the earning action

// A three-step episode (one leg): the robot sees image A and acts (a0), then image B and acts (a1), then
// image C. Turning right at A (a0 level >= 5) gives `now` at once, on B's step, and `later` two steps after
// it, on C's step; turning left gives `left_now` on B's step. Every other step gives 0. The scalar route,
// with the reward as the interest and r its sign: CRBP credits a0 with B's step and the irrelevant a1 with
// C's.
class DelayedReward final : public learn::Signal {
 public:
  DelayedReward(double now, double later, double left_now) : now_(now), later_(later), left_now_(left_now) {}
  void reset() override { calls_ = 0; }
  learn::Feedback step(const learn::SignalInput& in, std::span<float> map) override {
    learn::error_map(in, map);
    ++calls_;  // call k (from 1) of the leg comes after action a_(k-1)
    if (calls_ == 1) right_ = in.level_prev >= kRight;
    learn::Feedback fb;
    fb.tau = 50.0;
    if (calls_ == 1) fb.interest = right_ ? now_ : left_now_;
    if (calls_ == 2 && right_) fb.interest = later_;
    fb.r = fb.interest > 0 ? 1 : fb.interest < 0 ? -1 : 0;
    return fb;
  }
  std::string_view name() const override { return "delayed-reward"; }
  learn::MapInfo map_info() const override { return {}; }
  learn::Route route() const override { return learn::Route::kScalar; }
  void save(core::ByteWriter&) const override {}
  std::string restore(core::ByteReader&) override { return ""; }

 private:
  double now_, later_, left_now_;
  int calls_ = 0;
  bool right_ = false;
};

// A 40 x 10 image with a 4 x 4 white square at column `col` (col < 0: blank).
inline core::Image square_at(int col) {
  core::Image img(40, 10);
  for (int row = 3; row < 7 && col >= 0; ++row)
    for (int c = col; c < col + 4; ++c) img.at(c, row) = 1.0f;
  return img;
}

// The share of right turns at image A over the last 500 of 3000 episodes of the task (a leg each: images A,
// B, then C), for a learner made with a DelayedReward signal.
inline double right_share(agent::Learner& l) {
  const core::Image images[3] = {square_at(5), square_at(30), square_at(-1)};
  constexpr int kEpisodes = 3000, kCounted = 500;
  int right = 0;
  for (int e = 0; e < kEpisodes; ++e) {
    agent::begin_leg_learner(l);
    for (int t = 0; t < 3; ++t) {
      agent::StepInfo info;
      const int level = agent::learner_step(l, images[t], info);
      if (t == 0 && e >= kEpisodes - kCounted) right += level >= kRight;
    }
  }
  return static_cast<double>(right) / kCounted;
}

}  // namespace autotelic::testing_support
