#include "autotelic/sim/senses/heading.hpp"

#include <algorithm>
#include <cmath>

#include "autotelic/core/check.hpp"
#include "autotelic/core/vec2.hpp"

namespace autotelic::sim {

void sense_heading(const HeadingParams& p, double heading_rad, std::span<float> out) {
  AUTOTELIC_ASSERT(p.cells > 0 && static_cast<int>(out.size()) == p.cells);
  AUTOTELIC_ASSERT(p.bump_width_deg > 0.0);
  const double width = core::deg_to_rad(p.bump_width_deg);
  for (int k = 0; k < p.cells; ++k) {
    const double direction = core::deg_to_rad(k * 360.0 / p.cells);
    const double off = std::abs(core::wrap_angle(heading_rad - direction));
    out[k] = static_cast<float>(std::max(0.0, 1.0 - off / width));
  }
}

}  // namespace autotelic::sim
