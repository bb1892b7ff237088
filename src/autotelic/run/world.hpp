#pragma once
// The world as the run loop sees it: the arena, the camera and the buffers of one observation, made once.

#include <array>

#include "autotelic/run/config.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/camera.hpp"

namespace autotelic::run {

struct World {
  sim::ArenaParams arena;
  sim::CameraParams camera;
  sim::ArenaState state;
  sim::CameraFrame frame;             ///< the last observation; frame.image is S_t
  std::array<sim::Body, 2> bodies{};  ///< scratch for the robots in the arena
};

/// A world laid out as `config` says, with the developing robot at `heading_rad`.
World make_world(const Config& config, double heading_rad);

/// Step 1: observe the current sensory state S_t (renders world.frame).
void observe(World& world);

/// Step 9: perform the motor level (0..8) for one time step.
void act(World& world, int motor_level);

/// True when any part of the moving decoy is in the last observation.
bool decoy_in_view(const World& world);

}  // namespace autotelic::run
