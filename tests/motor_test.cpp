#include "autotelic/sim/motor.hpp"

#include <gtest/gtest.h>

#include <array>

#include "autotelic/core/vec2.hpp"

using namespace autotelic::sim;

TEST(Motor, LevelCountsOnesWhateverTheirOrder) {
  const std::array<float, 8> a = {1, 0, 0, 1, 0, 0, 0, 1};
  const std::array<float, 8> b = {0, 0, 0, 0, 0, 1, 1, 1};
  EXPECT_EQ(motor_level(a), 3);
  EXPECT_EQ(motor_level(b), 3);
}

TEST(Motor, AllZerosTurnsLeftFastAllOnesRightFastHalfStops) {
  const double kMax = 65.0;
  EXPECT_DOUBLE_EQ(motor_turn_rate_rad_s(0, kMax), autotelic::core::deg_to_rad(65.0));
  EXPECT_DOUBLE_EQ(motor_turn_rate_rad_s(8, kMax), -autotelic::core::deg_to_rad(65.0));
  EXPECT_DOUBLE_EQ(motor_turn_rate_rad_s(4, kMax), 0.0);
}

TEST(Motor, NineLevelsAreEvenlySpacedAndMonotone) {
  const double kMax = 65.0;
  for (int k = 0; k < 8; ++k) {
    const double gap = motor_turn_rate_rad_s(k, kMax) - motor_turn_rate_rad_s(k + 1, kMax);
    EXPECT_NEAR(gap, autotelic::core::deg_to_rad(65.0 / 4), 1e-12) << "level " << k;
  }
}

TEST(Motor, InputIsLevelOverEight) {
  EXPECT_FLOAT_EQ(motor_input(0), 0.0f);
  EXPECT_FLOAT_EQ(motor_input(4), 0.5f);
  EXPECT_FLOAT_EQ(motor_input(8), 1.0f);
}

TEST(Motor, DriveGroupsCountsMapToSpeedsAsTheTurnGroupsDo) {
  const double kMaxTurn = 65.0, kMaxSpeed = 0.3;
  EXPECT_DOUBLE_EQ(motor_speed_mps(0, kMaxSpeed), -0.3);  // all zeros: backward at the top speed
  EXPECT_DOUBLE_EQ(motor_speed_mps(8, kMaxSpeed), 0.3);   // all ones: forward at it
  EXPECT_DOUBLE_EQ(motor_speed_mps(4, kMaxSpeed), 0.0);   // equal counts: still
  for (int k = 0; k <= 8; ++k) {
    // The same fraction of the top value as the turn group's, in the same nine even steps.
    const double turn_fraction = motor_turn_rate_rad_s(k, kMaxTurn) / autotelic::core::deg_to_rad(kMaxTurn);
    EXPECT_NEAR(motor_speed_mps(k, kMaxSpeed) / kMaxSpeed, -turn_fraction, 1e-15) << "level " << k;
    const MotorCommand c = motor_command(k, 8 - k, kMaxTurn, kMaxSpeed);
    EXPECT_DOUBLE_EQ(c.turn_rad_s, motor_turn_rate_rad_s(k, kMaxTurn));
    EXPECT_DOUBLE_EQ(c.speed_mps, motor_speed_mps(8 - k, kMaxSpeed));
  }
}

// A mobile robot's 16 bits (docs/how-to/drives.md): bits 0-7 the turn group, bits 8-15 the drive group.
TEST(Motor, EachGroupsLevelCountsTheOnesOfItsOwnEightBits) {
  const std::array<float, 16> bits = {1, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 1, 1};
  EXPECT_EQ(group_level(bits, kTurnGroup), 3);
  EXPECT_EQ(group_level(bits, kDriveGroup), 7);
  const std::array<float, 8> paper = {0, 1, 1, 0, 0, 0, 0, 0};
  EXPECT_EQ(group_level(paper, kTurnGroup), motor_level(paper));
}
