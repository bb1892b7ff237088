// The controller driven from outside (agent/external.hpp) through the open step: experiment::step performs
// the level it was given, and a checkpoint keeps it.

#include "autotelic/agent/external.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "autotelic/core/bytes.hpp"
#include "autotelic/experiment/step.hpp"
#include "scenes.hpp"

using namespace autotelic;

namespace {

constexpr double kTolRad = 1e-12;

}  // namespace

TEST(ActionController, StepPerformsTheLevelItWasGiven) {
  experiment::RunState s = experiment::start_run(scenes::paper_internal());
  auto owned = std::make_unique<agent::ActionController>();
  agent::ActionController* action = owned.get();
  s.controller = std::move(owned);
  action->set_level(0);  // k = 0: fast left, 65 deg/s for 0.1 s
  const double before = s.world.state.heading_rad;
  experiment::step(s);
  EXPECT_NEAR(std::remainder(s.world.state.heading_rad - before, 2 * std::numbers::pi), core::deg_to_rad(6.5),
              kTolRad);
  action->set_level(4);  // stop
  const double stopped = s.world.state.heading_rad;
  experiment::step(s);
  EXPECT_NEAR(s.world.state.heading_rad, stopped, kTolRad);
}

TEST(ActionController, AStopLevelUntilOneIsSet) {
  agent::ActionController action;
  agent::StepInfo info;
  EXPECT_EQ(action.decide(core::Image(40, 10), info), 4);
  EXPECT_FALSE(info.has_feedback);
}

TEST(ActionController, SaveAndRestoreKeepTheLevel) {
  agent::ActionController a, b;
  a.set_level(7);
  core::ByteWriter out;
  a.save(out);
  core::ByteReader in(out.bytes());
  EXPECT_EQ(b.restore(in), "");
  EXPECT_EQ(b.level(), 7);
}

TEST(ActionController, RestoreRefusesALevelOutOfRange) {
  core::ByteWriter out;
  out.put<std::uint8_t>(9);
  core::ByteReader in(out.bytes());
  agent::ActionController b;
  EXPECT_NE(b.restore(in), "");
}
