#include "autotelic/sim/world.hpp"

#include "autotelic/sim/motor.hpp"

namespace autotelic::sim {

World make_world(const ArenaParams& arena, const CameraParams& camera, double heading_rad) {
  World w;
  w.arena = arena;
  w.camera = camera;
  w.state = make_arena(w.arena, heading_rad);
  w.frame = make_camera_frame(w.camera);
  return w;
}

void observe(World& w, core::Rng& rng) {
  render(w.camera, {0.0, 0.0}, w.state.heading_rad, w.state.bodies, w.frame);
  if (w.camera.noise_sigma > 0.0 || w.camera.dropout > 0.0) add_noise(w.camera, rng, w.frame.image);
}

void act(World& w, int motor_level, core::Rng& rng) {
  step(w.arena, w.state, motor_turn_rate_rad_s(motor_level, w.arena.max_turn_deg_s), rng);
}

bool in_view(const World& w, int index) { return body_in_view(w.frame, index); }

bool decoy_in_view(const World& w) {
  return w.state.leg_body >= 0 && body_in_view(w.frame, w.state.leg_body);
}

}  // namespace autotelic::sim
