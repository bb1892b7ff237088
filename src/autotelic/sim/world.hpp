#pragma once
// The world as the step sees it: the arena, the camera and the buffers of one observation, made once.

#include "autotelic/core/rng.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/camera.hpp"

namespace autotelic::sim {

struct World {
  ArenaParams arena;
  CameraParams camera;
  ArenaState state;
  CameraFrame frame;  ///< the last observation; frame.image is S_t
};

/// A world with the developing robot at `heading_rad`, its buffers sized.
World make_world(const ArenaParams& arena, const CameraParams& camera, double heading_rad);

/// Step 1: observe the current sensory state S_t (renders world.frame, then adds the camera's noise from
/// `rng`, the run's world stream, when the camera has any). Never allocates.
void observe(World& world, core::Rng& rng);

/// Step 9: perform the motor level (0..8) for one time step; `rng` is the run's world stream.
void act(World& world, int motor_level, core::Rng& rng);

/// True when any part of body `index` (into state.bodies) is in the last observation.
bool in_view(const World& world, int index);

/// True when any part of the leg body (the paper's moving decoy) is in the last observation.
bool decoy_in_view(const World& world);

/// The bearing of body `index` as the last observation saw it (sim::bearing_rad then, computed by the
/// camera).
inline double seen_bearing_rad(const World& world, int index) { return world.frame.bearing_rad[index]; }

/// The leg body's bearing as the last observation saw it; 0 when there is none.
inline double seen_decoy_bearing_rad(const World& world) {
  return world.state.leg_body >= 0 ? seen_bearing_rad(world, world.state.leg_body) : 0.0;
}

}  // namespace autotelic::sim
