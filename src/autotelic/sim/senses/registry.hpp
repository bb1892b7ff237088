#pragma once
// The senses by name (docs/how-to/senses.md): what `senses` may list, each sense's bank (its shape and its
// cells' bearings) and the pure function that writes its cells of S_t. A fifth sense is one file beside this
// one and a line in the registry (registry.cpp); the learner and the signals only ever see the banks.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/core/bank.hpp"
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

}  // namespace autotelic::sim
