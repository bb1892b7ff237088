#include "autotelic/sim/world.hpp"

#include <algorithm>
#include <utility>

#include "autotelic/core/check.hpp"
#include "autotelic/sim/motor.hpp"

namespace autotelic::sim {

World make_world(const ArenaParams& arena, const CameraParams& camera, double heading_rad) {
  return make_world(arena, camera, SensesParams{}, heading_rad);
}

World make_world(const ArenaParams& arena, const CameraParams& camera, const SensesParams& senses,
                 double heading_rad) {
  World w;
  w.arena = arena;
  w.camera = camera;
  w.senses = senses;
  w.layout = make_bank_layout(senses, camera);
  w.state = make_arena(w.arena, heading_rad);
  w.frame = make_camera_frame(w.camera);
  for (std::size_t i = 0; i < w.layout.banks.size(); ++i) {
    const SenseEntry* entry = find_sense(w.layout.banks[i].name);
    AUTOTELIC_ASSERT(entry != nullptr);  // validate() refused any other name
    w.sense_of.push_back(entry);
    if (entry->source == SenseSource::kLastError) w.error_bank = static_cast<int>(i);
  }
  // The camera alone keeps the paper's path: frame.image is S_t, no copy.
  if (!camera_alone(senses)) w.s.assign(static_cast<std::size_t>(w.layout.s_size), 0.0f);
  return w;
}

void observe(World& w, core::Rng& rng) {
  render(w.camera, w.state.robot_pos, w.state.heading_rad, w.state.bodies, w.frame);
  if (w.s.empty()) {  // the camera alone (the paper)
    if (w.camera.noise_sigma > 0.0 || w.camera.dropout > 0.0) add_noise(w.camera, rng, w.frame.image);
    return;
  }
  for (std::size_t i = 0; i < w.sense_of.size(); ++i)
    w.sense_of[i]->sense(w, rng, bank_cells(w, static_cast<int>(i)));
}

std::span<float> bank_cells(World& w, int index) {
  const std::span<const float> cells = bank_cells(std::as_const(w), index);  // the cells of w's own buffers
  return {const_cast<float*>(cells.data()), cells.size()};
}

std::span<const float> bank_cells(const World& w, int index) {
  const core::Bank& b = w.layout.banks[static_cast<std::size_t>(index)];
  if (w.s.empty()) return w.frame.image.view();
  return std::span<const float>(w.s).subspan(static_cast<std::size_t>(b.s_offset),
                                             static_cast<std::size_t>(b.size()));
}

void fill_error_bank(World& w, std::span<const float> last_error) {
  if (w.error_bank < 0) return;
  const std::span<float> out = bank_cells(w, w.error_bank);
  if (last_error.empty()) {
    std::fill(out.begin(), out.end(), 0.0f);
    return;
  }
  AUTOTELIC_ASSERT(last_error.size() == out.size());
  std::copy(last_error.begin(), last_error.end(), out.begin());
}

void act(World& w, int turn_level, int drive_level, core::Rng& rng) {
  step(w.arena, w.state,
       motor_command(turn_level, drive_level, w.arena.max_turn_deg_s, w.arena.mobile.max_speed_mps), rng);
}

bool in_view(const World& w, int index) { return body_in_view(w.frame, index); }

bool decoy_in_view(const World& w) {
  return w.state.leg_body >= 0 && body_in_view(w.frame, w.state.leg_body);
}

}  // namespace autotelic::sim
