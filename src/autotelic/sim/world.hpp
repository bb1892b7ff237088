#pragma once
// The world as the step sees it: the arena, the senses and the buffers of one observation, made once.

#include <span>
#include <vector>

#include "autotelic/core/bank.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/sim/arena.hpp"
#include "autotelic/sim/camera.hpp"
#include "autotelic/sim/motor.hpp"
#include "autotelic/sim/senses/registry.hpp"

namespace autotelic::sim {

struct World {
  ArenaParams arena;
  CameraParams camera;
  SensesParams senses;
  core::BankLayout layout;  ///< S's banks (and P's)
  ArenaState state;
  CameraFrame frame;  ///< the camera's last render (the measures' view of the world); with the camera alone,
                      ///< frame.image is S_t
  std::vector<const SenseEntry*> sense_of;  ///< per bank of the layout, its sense
  std::vector<float> s;                     ///< S_t when there is more than the camera (else empty)
  int error_bank =
      -1;  ///< the index of the bank fed from the last error (the `error` sense) in the layout, or -1
};

/// A world with the developing robot at `heading_rad` and the paper's one sense, its buffers sized.
World make_world(const ArenaParams& arena, const CameraParams& camera, double heading_rad);

/// The same with `senses` (validated) in place of the camera alone.
World make_world(const ArenaParams& arena, const CameraParams& camera, const SensesParams& senses,
                 double heading_rad);

/// Step 1: observe the current sensory state S_t. The camera renders world.frame (always: the measures
/// read it), then each sense writes its bank in order, drawing its noise from `rng`, the run's world stream
/// (the camera alone: its noise added to frame.image, which is S_t). The `error` bank is left for the step to
/// fill (fill_error_bank): E_(t-1) is the learner's, not the world's. Never allocates.
void observe(World& world, core::Rng& rng);

/// S_t of the last observation: every bank, in the layout's order.
inline std::span<const float> sensed(const World& world) {
  return world.s.empty() ? std::span<const float>(world.frame.image.data) : std::span<const float>(world.s);
}

/// The cells of bank `index` in S_t.
std::span<float> bank_cells(World& world, int index);
std::span<const float> bank_cells(const World& world, int index);

/// Writes E_(t-1), the last error of the predicted banks (`last_error`, P's size, or empty for none: zeros),
/// into the `error` bank of S_t, when the senses have one.
void fill_error_bank(World& world, std::span<const float> last_error);

/// Step 9: perform the motor levels (0..8 each; the drive group's only moves a mobile robot) for one time
/// step; `rng` is the run's world stream.
void act(World& world, int turn_level, int drive_level, core::Rng& rng);

/// The paper's step 9: the turn level alone (the drive group still).
inline void act(World& world, int turn_level, core::Rng& rng) { act(world, turn_level, kStopLevel, rng); }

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
