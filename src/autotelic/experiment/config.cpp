// The config's derived sizes: what follows from its keys without being a key (the network's banks, the
// centroid grid, P's layout over the senses). Every key is composed in config_keys.hpp; reading is in
// config_read.cpp, writing and listing in config_write.cpp, the checks in config_check.cpp.

#include "autotelic/experiment/config.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "autotelic/agent/learners.hpp"
#include "autotelic/core/check.hpp"
#include "autotelic/experiment/config_keys.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::experiment {
namespace {

// The banks' part of the signals' and the learner's params: P's layout, the camera's place in it, and each
// cell's bearing and weight for the bearing fusion.
void derive_banks(Config& c) {
  learn::CentroidParams& cp = c.signal.centroid;
  c.learning.banks = {};
  cp.camera_offset = 0;
  cp.cells = static_cast<int>(
      std::clamp<long long>(static_cast<long long>(c.camera.width) * c.camera.height, 0, 1 << 30));
  cp.cell_bearing_rad.clear();
  cp.cell_weight.clear();
  cp.column_rad = core::deg_to_rad(c.camera.fov_deg) / std::max(1, c.camera.width);
  if (!detail::senses_known(c.senses) || c.camera.width < 1 || c.camera.height < 1 ||
      static_cast<long long>(c.camera.width) * c.camera.height > (1 << 20))
    return;  // a config validate() refuses
  core::BankLayout layout = sim::make_bank_layout(c.senses, c.camera);
  if (cp.fusion == learn::Fusion::kBearing) {  // the camera alone too: the 1-D rule on its columns
    cp.cell_bearing_rad.assign(static_cast<std::size_t>(layout.p_size),
                               std::numeric_limits<double>::quiet_NaN());
    cp.cell_weight.assign(static_cast<std::size_t>(layout.p_size), 0.0f);
    for (const core::Bank& b : layout.banks) {
      if (!b.predicted) continue;
      for (int i = 0; i < b.size(); ++i) {
        const auto at = static_cast<std::size_t>(b.p_offset + i);
        if (b.has_bearings()) cp.cell_bearing_rad[at] = b.cell_bearing_rad[static_cast<std::size_t>(i)];
        cp.cell_weight[at] = static_cast<float>(b.weight);
      }
    }
    learn::set_fusion_cells(cp);
  }
  if (sim::camera_alone(c.senses)) return;  // the paper's: S is P, no layout for the learner
  c.network.state = layout.s_size;
  c.network.prediction = layout.p_size;
  cp.cells = layout.p_size;
  if (const core::Bank* cam = layout.find("camera"); cam != nullptr && cam->predicted)
    cp.camera_offset = cam->p_offset;
  c.learning.banks = std::move(layout);
}

}  // namespace

void detail::derive(Config& c) {
  // In 64 bits: the sizes are validated after this, and an absurd width x height must not overflow first.
  const long long cells = static_cast<long long>(c.camera.width) * c.camera.height;
  c.network.state = c.network.prediction = static_cast<int>(std::clamp<long long>(cells, 0, 1 << 30));
  c.network.context = c.network.hidden;
  c.network.value = agent::learner_value_units(c.learning.learner);
  // A mobile robot's second motor group (docs/how-to/drives.md): Mout 8 + 8 bits, Min the two levels.
  c.network.motor_in = c.world.mobile.mobile ? 2 : 1;
  c.network.motor_out = c.world.mobile.mobile ? 2 * sim::kMotorBits : sim::kMotorBits;
  c.signal.centroid.width = c.camera.width;
  c.signal.centroid.height = c.camera.height;
  c.signal.centroid.center_col = 0.5 * (c.camera.width - 1);
  c.signal.centroid.center_row = 0.5 * (c.camera.height - 1);
  derive_banks(c);
  c.signal.rnd.net.inputs = c.network.state;
  c.signal.icm.net.inputs = c.network.state;
  c.signal.count.inputs = c.signal.re3.inputs = c.signal.disagreement.inputs = c.network.state;
}

}  // namespace autotelic::experiment
