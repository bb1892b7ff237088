#include "autotelic/run/world.hpp"

#include "autotelic/sim/motor.hpp"

namespace autotelic::run {

World make_world(const Config& config, double heading_rad) {
  World w;
  w.arena = config.world;
  w.camera = config.camera;
  w.state = sim::make_arena(w.arena, heading_rad);
  w.frame = sim::make_camera_frame(w.camera);
  return w;
}

void observe(World& w) {
  const int n = sim::visible_bodies(w.arena, w.state, w.bodies);
  sim::render(w.camera, {0.0, 0.0}, w.state.heading_rad, std::span(w.bodies.data(), n), w.frame);
}

void act(World& w, int motor_level) {
  sim::step(w.arena, w.state, sim::motor_turn_rate_rad_s(motor_level, w.arena.max_turn_deg_s));
}

// The moving decoy is always body 0 (sim::visible_bodies).
bool decoy_in_view(const World& w) { return sim::body_in_view(w.frame, 0); }

}  // namespace autotelic::run
