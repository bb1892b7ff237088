#pragma once
// The signals by name: what `learning.signal` may say, what `autotelic keys` lists, and what the error for
// an unknown name offers instead.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/count.hpp"
#include "autotelic/learn/signals/disagreement.hpp"
#include "autotelic/learn/signals/drives.hpp"
#include "autotelic/learn/signals/e3b.hpp"
#include "autotelic/learn/signals/episodic.hpp"
#include "autotelic/learn/signals/icm.hpp"
#include "autotelic/learn/signals/learning_progress.hpp"
#include "autotelic/learn/signals/mix.hpp"
#include "autotelic/learn/signals/progress_centroid.hpp"
#include "autotelic/learn/signals/re3.hpp"
#include "autotelic/learn/signals/ride.hpp"
#include "autotelic/learn/signals/rnd.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::learn {

/// The parameters of every signal, each in its own struct (the config's `signal.*` keys).
struct SignalParams {
  CentroidParams centroid;  ///< the map route's (error-centroid, error-magnitude-centroid, visual-centroid,
                            ///< progress-centroid) and the error threshold of the boredom rule
  ProgressCentroidParams progress;           ///< progress-centroid
  LearningProgressParams learning_progress;  ///< learning-progress
  ComparisonParams comparison;    ///< the scalar route's (prediction-error, learning-progress, rnd, drives)
  RndSignalParams rnd;            ///< rnd
  DrivesSignalParams drives;      ///< drives
  MixParams mix;                  ///< mix: its parts and their weights
  IcmSignalParams icm;            ///< the ICM networks of icm, e3b, ride and episodic (each its own)
  E3bSignalParams e3b;            ///< e3b
  RideSignalParams ride;          ///< ride
  EpisodicSignalParams episodic;  ///< episodic
  CountSignalParams count;        ///< count
  Re3SignalParams re3;            ///< re3
  DisagreementSignalParams disagreement;  ///< disagreement
};

/// The signals' config keys (`signal.*`) but the drives' (`drives.reward`, listed with the drives).
template <class V>
void visit_keys(SignalParams& s, core::Keys<V>& v) {
  visit_keys(s.centroid, v);
  visit_keys(s.progress, v);
  visit_keys(s.learning_progress, v);
  visit_keys(s.comparison, v);
  visit_keys(s.rnd, v);
  visit_keys(s.mix, v);
  visit_keys(s.icm, v);
  visit_keys(s.e3b, v);
  visit_keys(s.ride, v);
  visit_keys(s.episodic, v);
  visit_keys(s.count, v);
  visit_keys(s.re3, v);
  visit_keys(s.disagreement, v);
}

/// One registered signal.
struct SignalEntry {
  std::string_view name;     ///< as in configs
  std::string_view summary;  ///< one line for `autotelic keys`
  std::unique_ptr<Signal> (*make)(const SignalParams&, std::uint64_t seed);
  /// True for a signal that reads the camera image as an image (its view's thirds, a network on its
  /// pixels): it refuses any senses but the camera alone (docs/how-to/senses.md).
  bool camera_only = false;
  /// True for a signal made of other signals (mix): it cannot be a part of itself, and the config checks
  /// its parts as it checks a signal.
  bool mixes = false;
  /// True for a signal that reads the drives' well-being (drives): with the drives off it never reinforces.
  bool reads_wellbeing = false;
  /// True for a signal that counts every cell of S_t above 0, not an error (visual-centroid): a predicted
  /// bank that always reads something (SenseEntry::always_reads) outweighs the camera in a bearing fusion.
  bool counts_lit_cells = false;
  /// True for a signal that reads the score of the leg body (external-score): in a world without a leg body
  /// its interest is 0 on every step.
  bool reads_score = false;
};

/// The entry of `name`, or nullptr.
const SignalEntry* find_signal(std::string_view name);

/// Every signal, in the order `autotelic keys` lists them.
std::span<const SignalEntry> signal_registry();

/// The signal named `name`, or nullptr for an unknown name. A signal that draws random numbers (rnd) takes
/// them from run seed `seed`'s signal stream.
std::unique_ptr<Signal> make_signal(std::string_view name, const SignalParams& params,
                                    std::uint64_t seed = 0);

/// The registered names, comma separated, for error messages and `autotelic keys`.
std::string signal_names();

}  // namespace autotelic::learn
