#include "autotelic/sim/senses/registry.hpp"

#include <algorithm>
#include <array>

#include "autotelic/core/check.hpp"
#include "autotelic/sim/world.hpp"

namespace autotelic::sim {
namespace {

core::Bank camera_bank(const SensesParams&, const CameraParams& camera) {
  core::Bank b;
  b.width = camera.width;
  b.height = camera.height;
  // A cell's bearing is its column's centre: the left edge is +fov/2 (rays are cast clockwise from it).
  const double fov = core::deg_to_rad(camera.fov_deg);
  b.cell_bearing_rad.resize(static_cast<std::size_t>(b.size()));
  for (int row = 0; row < b.height; ++row) {
    for (int col = 0; col < b.width; ++col)
      b.cell_bearing_rad[static_cast<std::size_t>(row * b.width + col)] =
          0.5 * fov - (col + 0.5) * fov / b.width;
  }
  return b;
}

void camera_sense(World& w, core::Rng& rng, std::span<float> out) {
  if (w.camera.noise_sigma > 0.0 || w.camera.dropout > 0.0) add_noise(w.camera, rng, w.frame.image);
  std::copy(w.frame.image.data.begin(), w.frame.image.data.end(), out.begin());
}

core::Bank sonar_bank(const SensesParams&, const CameraParams&) {
  core::Bank b;
  b.width = kSonarCells;
  const auto bearings = sonar_cell_bearings_rad();
  b.cell_bearing_rad.assign(bearings.begin(), bearings.end());
  return b;
}

void sonar_sense(World& w, core::Rng& rng, std::span<float> out) {
  sense_sonar(w.senses.sonar_ring, w.arena.wall_radius_m, w.state.robot_pos, w.state.heading_rad,
              w.state.bodies, rng, out);
}

core::Bank heading_bank(const SensesParams& senses, const CameraParams&) {
  core::Bank b;
  b.width = senses.compass.cells;
  return b;
}

void heading_sense(World& w, core::Rng&, std::span<float> out) {
  sense_heading(w.senses.compass, w.state.heading_rad, out);
}

// E_(t-1)'s size is P's: the layout sets it once the predicted banks are known.
core::Bank error_bank(const SensesParams&, const CameraParams&) { return {}; }

// The step writes E_(t-1) (fill_error_bank): what the learner computed is not the world's to give.
void error_sense(World&, core::Rng&, std::span<float>) {}

const std::array<SenseEntry, 4> kRegistry = {{
    {"camera", "the 40 x 10 gray image of the 120 degree blobfinder camera (the paper's); predicted", true,
     camera_bank, camera_sense},
    {"sonar", "the Pioneer 2's ring of 16 sonars: 1 - range / sonar.max_range_m each; predicted", true,
     sonar_bank, sonar_sense, true},
    {"heading", "a 12-cell compass, a bump of 30 degrees at the heading; input only", false, heading_bank,
     heading_sense},
    {"error", "E_(t-1), the last error map of the predicted banks; input only", false, error_bank,
     error_sense, false, -1.0f, 1.0f, SenseSource::kLastError},  // E = S - P, S and P in [0, 1]
}};

}  // namespace

const SenseSettings& SensesParams::settings(std::string_view name) const {
  if (name == "camera") return camera;
  if (name == "sonar") return sonar;
  if (name == "heading") return heading;
  AUTOTELIC_ASSERT(name == "error");
  return error;
}

SenseSettings& SensesParams::settings(std::string_view name) {
  return const_cast<SenseSettings&>(static_cast<const SensesParams&>(*this).settings(name));
}

std::span<const SenseEntry> sense_registry() { return kRegistry; }

const SenseEntry* find_sense(std::string_view name) {
  for (const SenseEntry& e : kRegistry) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::string sense_names() {
  std::string names;
  for (const SenseEntry& e : kRegistry) names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

SenseSource source_of(const core::Bank& b) {
  const SenseEntry* entry = find_sense(b.name);
  return entry != nullptr ? entry->source : SenseSource::kWorld;
}

bool reads_last_error(const core::BankLayout& layout) {
  return std::any_of(layout.banks.begin(), layout.banks.end(),
                     [](const core::Bank& b) { return source_of(b) == SenseSource::kLastError; });
}

bool camera_alone(const SensesParams& senses) {
  return senses.names.size() == 1 && senses.names[0] == "camera" && senses.camera.predict;
}

core::BankLayout make_bank_layout(const SensesParams& senses, const CameraParams& camera) {
  core::BankLayout layout;
  for (const std::string& name : senses.names) {
    const SenseEntry* entry = find_sense(name);
    AUTOTELIC_ASSERT(entry != nullptr);
    core::Bank b = entry->bank(senses, camera);
    b.name = name;
    b.predicted = entry->can_predict && senses.settings(name).predict;
    b.weight = senses.settings(name).weight;
    layout.banks.push_back(std::move(b));
  }
  for (core::Bank& b : layout.banks) {
    if (!b.predicted) continue;
    b.p_offset = layout.p_size;
    layout.p_size += b.size();
  }
  for (core::Bank& b : layout.banks) {
    if (source_of(b) == SenseSource::kLastError) {
      // One predicted bank: E keeps its shape (a 40 x 10 error image); several: one strip in P's order.
      const auto one = std::count_if(layout.banks.begin(), layout.banks.end(),
                                     [](const core::Bank& x) { return x.predicted; });
      const auto first = std::find_if(layout.banks.begin(), layout.banks.end(),
                                      [](const core::Bank& x) { return x.predicted; });
      if (one == 1) {
        b.width = first->width;
        b.height = first->height;
      } else {
        b.width = layout.p_size;
        b.height = 1;
      }
    }
    b.s_offset = layout.s_size;
    layout.s_size += b.size();
  }
  return layout;
}

}  // namespace autotelic::sim
