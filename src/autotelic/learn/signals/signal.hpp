#pragma once
// Steps 2 and 3: from what the robot saw and what it had predicted, a reinforcement r in {-1, 0, +1} and
// a temperature tau in [0, 100]. One small interface, several signals (docs/model.md, Reinforcement), each in
// its own file and found by name in registry.hpp.

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "autotelic/core/bank.hpp"
#include "autotelic/core/bytes.hpp"
#include "autotelic/core/check.hpp"

namespace autotelic::learn {

/// A weighted centroid on the camera's 40 x 10 grid, in cell units (column 0..39, row 0..9). Fused by
/// bearing (signal.fusion = "bearing"), col is the fused bearing in camera columns from the centre column
/// (so outside 0..39 behind the lens) and row the centre row.
struct Centroid {
  bool present = false;  ///< false when no cell had weight
  double col = 0.0;
  double row = 0.0;
};

/// The most signals a `mix` may weigh (`[signal.mix]`, docs/how-to/drives.md): Feedback and the learner's
/// StepInfo carry one interest per part in arrays of this size.
inline constexpr int kMaxMixParts = 8;

/// What steps 2 and 3 hand to the learning and control phases.
struct Feedback {
  int r = 0;              ///< +1 reward, -1 punishment, 0 skip learning (steps 5 and 6)
  double tau = 0.0;       ///< temperature for step 7
  Centroid centroid;      ///< the centroid of this step's map (for logs and figures)
  double interest = 0.0;  ///< the signal's own measure of the step (docs/beyond.md): on the map route the
                          ///< number of cells above the threshold, on the scalar route the one number
  /// Route::kMixed only: the actor-critic's reward R_t, the weighted sum of the parts' rewards (each part's
  /// r on the map route, its interest over its running spread on the scalar route). 0 otherwise.
  double reward = 0.0;
  int parts = 0;  ///< Route::kMixed only: how many parts the mix has (0 for any other signal)
  std::array<double, kMaxMixParts> part_interest{};  ///< the mix's parts' interests, in part order
};

/// What a signal sees at step t (docs/how-to/signals.md): S_t, P_(t-1), and what the robot saw and did at
/// t - 1. A signal is only asked from a leg's second step on, so all of it exists. S is in P's layout: the
/// predicted banks (the camera image alone, in the paper).
struct SignalInput {
  std::span<const float> s;       ///< S_t's predicted banks
  std::span<const float> p_prev;  ///< P_(t-1), the prediction of S_t
  std::span<const float> s_prev;  ///< S_(t-1)'s predicted banks
  int level_prev = 4;  ///< the motor level 0..8 of M_(t-1), the action that led from S_(t-1) to S_t
  /// the paper's score of S_t's leg body (1 - min(1, |bearing| / half-fov) in view, else 0): what an
  /// external signal rewards; internal ones ignore it
  double external_score = 0.0;
  const core::BankLayout* banks = nullptr;  ///< the banks of S and P; nullptr or empty: the camera alone
  double wellbeing = 0.0;  ///< W_t, the robot's well-being at step t (docs/how-to/drives.md: energy - pain -
                           ///< restlessness, weighted; 0 for a robot without drives): what `drives` reads
};

/// How a signal turns what it measures into reinforcement (docs/beyond.md, the two routes). The actor-critic
/// takes a map-route signal's r as its reward, a scalar-route signal's interest, and a mix's
/// Feedback::reward.
enum class Route {
  kMap,     ///< the centroid rule on a map: r from how the map's centroid moved
  kScalar,  ///< one number, the interest, against a running baseline
  kMixed,   ///< a weighted mix of other signals (`mix`): each part takes its own route
};

/// What a signal's map holds, so that pictures of it (report, live view) need not know the signal.
enum class MapKind {
  kError,     ///< the error map E_t = S_t - P_(t-1), values in [-1, 1]
  kImage,     ///< the camera image S_t itself, values in [0, 1]
  kProgress,  ///< learning progress per pixel (a fall in squared error), values in [-1, 1]
};

/// How to draw a signal's map: what it is, and above which value a cell counts toward the centroid.
struct MapInfo {
  MapKind kind = MapKind::kError;
  double threshold = 0.0;  ///< a cell counts when its value exceeds this
};

/// A source of reinforcement and temperature. One object per run; begin_trial() at every trial start and
/// reset() at every leg start (what a signal learns over many legs, such as baselines, histories and
/// networks, stays).
class Signal {
 public:
  virtual ~Signal() = default;
  /// Forgets what belongs to the previous steps of a leg (a leg start).
  virtual void reset() = 0;
  /// A trial starts (before its first leg's reset()): forgets what belongs to the last trial, for a signal
  /// whose episode is the trial (e3b's covariance, episodic's memory, ride's visit counts). In a world
  /// without a leg body a trial has one leg.
  virtual void begin_trial() {}
  /// Steps 2 and 3: writes the step's map (width * height values) to `map` and returns r, tau and the
  /// interest. Right after reset() there is no previous map, so a map-route signal's r is 0. Never
  /// allocates. A signal without a map of its own writes E_t = S_t - P_(t-1) there.
  virtual Feedback step(const SignalInput& in, std::span<float> map) = 0;
  /// The name used in configs: "error-centroid", "visual-centroid", ...
  virtual std::string_view name() const = 0;
  /// What the map shows and its threshold.
  virtual MapInfo map_info() const = 0;
  /// The route of its reinforcement.
  virtual Route route() const { return Route::kMap; }
  /// Appends the signal's whole state (what step() remembers), for checkpoints.
  virtual void save(core::ByteWriter& out) const = 0;
  /// Restores what save() wrote into a signal made with the same parameters; "" or what is wrong.
  virtual std::string restore(core::ByteReader& in) = 0;
};

/// Step 2's error map E_t = S_t - P_(t-1), written to `map`.
inline void error_map(const SignalInput& in, std::span<float> map) {
  const std::size_t n = in.s.size();
  AUTOTELIC_ASSERT(in.p_prev.size() == n && map.size() == n);
  for (std::size_t i = 0; i < n; ++i) map[i] = in.s[i] - in.p_prev[i];
}

}  // namespace autotelic::learn
