#include "autotelic/agent/external.hpp"

#include "autotelic/core/check.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::agent {

void ActionController::set_level(int level) {
  AUTOTELIC_ASSERT(level >= 0 && level <= sim::kMotorBits);
  level_ = level;
}

void ActionController::set_drive_level(int level) {
  AUTOTELIC_ASSERT(level >= 0 && level <= sim::kMotorBits);
  drive_level_ = level;
}

void ActionController::save(core::ByteWriter& out) const {
  out.put<std::uint8_t>(static_cast<std::uint8_t>(level_));
}

std::string ActionController::restore(core::ByteReader& in) {
  std::uint8_t level = 0;
  if (!in.get(level) || level > sim::kMotorBits) return "bad external controller state";
  level_ = level;
  return "";
}

}  // namespace autotelic::agent
