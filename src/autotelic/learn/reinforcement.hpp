#pragma once
// Steps 2 and 3: from what the robot saw and what it had predicted, a reinforcement r in {-1, 0, +1} and
// a temperature tau in [0, 100]. One small interface, several signals (SPEC.md, Reinforcement).

#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace autotelic::learn {

/// A weighted centroid on the 40 x 10 grid, in cell units (column 0..39, row 0..9).
struct Centroid {
  bool present = false;  ///< false when no cell had weight
  double col = 0.0;
  double row = 0.0;
};

/// What steps 2 and 3 hand to the learning and control phases.
struct Feedback {
  int r = 0;          ///< +1 reward, -1 punishment, 0 skip learning (steps 5 and 6)
  double tau = 0.0;   ///< temperature for step 7
  Centroid centroid;  ///< the centroid of this step's map (for logs and figures)
};

/// Constants of the centroid rules. Defaults from SPEC.md.
struct SignalParams {
  int width = 40;
  int height = 10;
  double error_threshold = 0.2;  ///< a cell counts when S_t - P_(t-1) exceeds this ("significantly greater");
                                 ///< SPEC.md's 0.3 lost the decoy too early (docs/reproduction.md)
  double center_col = 19.5;      ///< the map centre
  double center_row = 4.5;
  double stay_put_cells = 0.5;  ///< the centroid "stayed put" when it moved less than this
  double centred_cells = 1.0;   ///< ... and is "not centred" when farther than this from the centre
};

/// A source of reinforcement and temperature. One object per run; reset() at every leg start.
class Signal {
 public:
  virtual ~Signal() = default;
  /// Forgets everything about previous steps (a leg start).
  virtual void reset() = 0;
  /// Steps 2 and 3. `s` is S_t, `p_prev` is P_(t-1); writes the step's map (error map or the image's
  /// weights, width * height values) to `map` and returns r and tau. Right after reset() there is no
  /// previous map, so r is 0. Never allocates.
  virtual Feedback step(std::span<const float> s, std::span<const float> p_prev, std::span<float> map) = 0;
  /// The name used in configs: "error-centroid", "visual-centroid", ...
  virtual std::string_view name() const = 0;
};

/// The signal named `name`, or nullptr for an unknown name:
///   "error-centroid"           map S_t - P_(t-1); a cell weighs 1 when above error_threshold (experiment 2)
///   "error-magnitude-centroid" the same map; a cell above error_threshold weighs its error value
///   "visual-centroid"          map S_t itself, a pixel weighs 1 when above 0; r is 0 unless this image
///                              and the previous one both have a centroid; tau is always 0 (experiment 1);
///                              p_prev is not read.
/// Thresholds are compared in float: a cell exactly at float(error_threshold) does not count.
std::unique_ptr<Signal> make_signal(std::string_view name, const SignalParams& params);

/// The names make_signal accepts, comma separated, for error messages and --help.
std::string signal_names();

/// The centroid of `weights` (width x height, non-negative); absent when all are zero.
Centroid weighted_centroid(std::span<const float> weights, int width, int height);

/// Euclidean distance of a centroid from the map centre, in cells.
double distance_from_center(const SignalParams& params, const Centroid& c);

/// The paper's r rule: -1 without a centroid now; +1 when there was none before and is one now; else +1
/// closer to the centre, -1 farther, 0 equal. `had_previous` false (first map of a leg) gives 0.
int centroid_reinforcement(const SignalParams& params, bool had_previous, const Centroid& prev,
                           const Centroid& now);

/// The paper's tau rule: 100 without a centroid now; 50 when it stayed put and is not centred; else 0.
double centroid_temperature(const SignalParams& params, bool had_previous, const Centroid& prev,
                            const Centroid& now);

}  // namespace autotelic::learn
