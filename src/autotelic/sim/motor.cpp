#include "autotelic/sim/motor.hpp"

#include <cstddef>

#include "autotelic/core/check.hpp"
#include "autotelic/core/vec2.hpp"

namespace autotelic::sim {

int motor_level(std::span<const float> bits) {
  AUTOTELIC_ASSERT(bits.size() == kMotorBits);
  int k = 0;
  for (float b : bits) k += b > 0.5f;
  return k;
}

int group_level(std::span<const float> bits, int group) {
  const auto first = static_cast<std::size_t>(group) * kMotorBits;
  AUTOTELIC_ASSERT(group >= 0 && first + kMotorBits <= bits.size());
  return motor_level(bits.subspan(first, kMotorBits));
}

double motor_turn_rate_rad_s(int level, double max_turn_deg_s) {
  AUTOTELIC_ASSERT(level >= 0 && level <= kMotorBits);
  return core::deg_to_rad(max_turn_deg_s) * (kStopLevel - level) / kStopLevel;
}

double motor_speed_mps(int level, double max_speed_mps) {
  AUTOTELIC_ASSERT(level >= 0 && level <= kMotorBits);
  return max_speed_mps * (level - kStopLevel) / kStopLevel;
}

MotorCommand motor_command(int turn_level, int drive_level, double max_turn_deg_s, double max_speed_mps) {
  return {motor_turn_rate_rad_s(turn_level, max_turn_deg_s), motor_speed_mps(drive_level, max_speed_mps)};
}

}  // namespace autotelic::sim
