#pragma once
// The senses by name (docs/how-to/senses.md): what `senses` may list, each sense's bank (its shape and its
// cells' bearings) and the pure function that writes its cells of S_t. A fifth sense is one file beside this
// one and a line in the registry (registry.cpp); the learner and the signals only ever see the banks.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/core/bank.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/sim/camera.hpp"
#include "autotelic/sim/senses/heading.hpp"
#include "autotelic/sim/senses/sonar.hpp"

namespace autotelic::sim {

struct World;

/// What every sense has: `sense.NAME.predict` and `sense.NAME.weight`.
struct SenseSettings {
  bool predict = true;  ///< its bank is in P too (the network predicts it and the signals read its error)
  double weight = 1.0;  ///< how much its cells count in the fused signals (docs/beyond.md)
};

/// The senses of the developing robot: which, in which order, and each one's constants.
struct SensesParams {
  std::vector<std::string> names = {"camera"};  ///< `senses`: S's banks in order; the paper's is the camera
  SenseSettings camera{true, 1.0};
  SenseSettings sonar{true, 1.0};
  SenseSettings heading{false, 1.0};  ///< input only (docs/beyond.md)
  SenseSettings error{false, 1.0};    ///< input only (docs/beyond.md)
  SonarParams sonar_ring;             ///< `sonar.*`
  HeadingParams compass;              ///< the compass's cells and bump

  /// The settings of sense `name` (one of the registry's).
  const SenseSettings& settings(std::string_view name) const;
  SenseSettings& settings(std::string_view name);
};

/// Where a sense's cells come from.
enum class SenseSource {
  kWorld,      ///< its `sense` function, from the world (after the camera's render)
  kLastError,  ///< E_(t-1) over the predicted banks, which the step writes (fill_error_bank): the learner's,
               ///< not the world's; its bank is shaped like P (the one predicted bank's shape, else a strip)
};

/// One registered sense.
struct SenseEntry {
  std::string_view name;     ///< as in configs
  std::string_view summary;  ///< one line for `autotelic keys`
  bool can_predict;          ///< false: input only (refused with sense.NAME.predict = true)
  /// Its bank's shape and cells' bearings (offsets are the layout's business).
  core::Bank (*bank)(const SensesParams&, const CameraParams&);
  /// Writes its cells of S_t into `out` from `world` (after the camera's render), drawing any noise from
  /// `rng`, the world stream. Never allocates.
  void (*sense)(World& world, core::Rng& rng, std::span<float> out);
  /// True when some cell of its bank reads above 0 whatever the world holds (every sonar sees the wall).
  bool always_reads = false;
  float low = 0.0f;   ///< the least value a cell takes (the environments' observation bounds)
  float high = 1.0f;  ///< the greatest
  SenseSource source = SenseSource::kWorld;
};

/// Every sense, in the order `autotelic keys` lists them.
std::span<const SenseEntry> sense_registry();

/// The sense named `name`, or nullptr.
const SenseEntry* find_sense(std::string_view name);

/// The registered names, comma separated, for messages.
std::string sense_names();

/// The layout of S and P for `senses` (validated: known names, none twice, input-only senses unpredicted).
core::BankLayout make_bank_layout(const SensesParams& senses, const CameraParams& camera);

/// True when a bank of `layout` is fed from the learner's last error (SenseSource::kLastError).
bool reads_last_error(const core::BankLayout& layout);

/// The source of bank `b`'s sense (kWorld for a name no sense has).
SenseSource source_of(const core::Bank& b);

/// True when `senses` is the paper's: the camera alone, predicted (S is the camera image itself).
bool camera_alone(const SensesParams& senses);

/// `senses`, the one key outside a table (TOML writes it before the first one).
template <class V>
void visit_senses_key(SensesParams& senses, core::Keys<V>& v) {
  v.key("senses", senses.names,
        "the banks of S in order (P: the predicted ones): any of " + sense_names() +
            ", each once ([\"camera\"]: the paper)");
}

/// Every registered sense's `sense.NAME.predict` and `sense.NAME.weight`, then the sonar ring's `sonar.*`.
template <class V>
void visit_keys(SensesParams& senses, core::Keys<V>& v) {
  for (const SenseEntry& e : sense_registry()) {
    const std::string n(e.name);
    SenseSettings& s = senses.settings(e.name);
    v.key("sense." + n + ".predict", s.predict,
          e.can_predict ? "the " + n + " bank is in P too (predicted, and read by the signals)"
                        : "the " + n + " bank is input only: must stay false");
    v.key("sense." + n + ".weight", s.weight,
          "how much the " + n + " bank's cells count in the fused signals (signal.fusion, the scalar route)",
          core::closed(0, 1000));
  }
  SonarParams& sonar = senses.sonar_ring;
  v.key("sonar.cone_deg", sonar.cone_deg, "each sonar's cone, full angle, degrees", core::open_low(0, 180));
  v.key("sonar.rays", sonar.rays, "rays spread across each sonar's cone", core::closed(1, kMaxSonarRays));
  v.key("sonar.max_range_m", sonar.max_range_m,
        "a sonar reads nothing beyond this, m (a cell is 1 - range / max_range)", core::open_low(0, 1000));
  v.key("sonar.noise_sigma", sonar.noise_sigma,
        "Gaussian noise on each sonar's range, m, from the world stream (0: none)", core::closed(0, 100));
}

}  // namespace autotelic::sim
