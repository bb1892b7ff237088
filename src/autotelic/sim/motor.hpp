#pragma once
// The paper's 8-bit motor code: the number of ones k sets the rotation speed, bit order is irrelevant. A
// mobile robot has a second group of 8, `drive`, read the same way for its speed (docs/how-to/drives.md).

#include <span>

#include "autotelic/sim/arena.hpp"

namespace autotelic::sim {

/// Motor levels: k = 0 (fast left) .. 8 (fast right), 4 stops. kMotorBits is the bits of one group.
inline constexpr int kMotorBits = 8;
inline constexpr int kStopLevel = 4;

/// A mobile robot's motor groups (docs/how-to/drives.md): Mout's bits 0-7 turn, bits 8-15 drive.
inline constexpr int kTurnGroup = 0;
inline constexpr int kDriveGroup = 1;
inline constexpr int kMotorGroupsMobile = 2;

/// The number of ones in an 8-bit pattern of 0.0f / 1.0f values (a value > 0.5 counts as a one).
int motor_level(std::span<const float> bits);

/// The level of motor group `group` of Mout's bits: the ones among bits 8 group .. 8 group + 7.
/// `bits` must hold that group (8 (group + 1) bits or more).
int group_level(std::span<const float> bits, int group);

/// Rotation speed of level k in rad/s, counter-clockwise positive: (4 - k) / 4 * max_turn.
double motor_turn_rate_rad_s(int level, double max_turn_deg_s);

/// Forward speed of drive level k in m/s: (k - 4) / 4 * max_speed (all ones: forward at it, none: backward).
double motor_speed_mps(int level, double max_speed_mps);

/// The command of the turn and drive groups' levels.
MotorCommand motor_command(int turn_level, int drive_level, double max_turn_deg_s, double max_speed_mps);

/// The Min input of the network for level k: k / 8.
inline float motor_input(int level) { return static_cast<float>(level) / kMotorBits; }

}  // namespace autotelic::sim
