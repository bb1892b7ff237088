#pragma once
// The scalar route from one number to r and tau (docs/beyond.md, Reinforcement comparison): the step's
// interest against a running baseline b and spread s (Sutton & Barto's reinforcement comparison) gives r; the
// paper's boredom rule on the error map gives tau. prediction-error, learning-progress and rnd share it.

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/signal.hpp"

namespace autotelic::learn {

/// How the scalar route compares and explores. Defaults from docs/beyond.md.
/// The scalar route's temperature rule (`signal.comparison_tau_rule`).
enum class TauRule {
  kBoredom,   ///< "boredom": tau 100 when no cell of E_t exceeds the error threshold, else 0
  kConstant,  ///< "constant": tau = ComparisonParams::tau always
};
inline constexpr core::Named<TauRule> kTauRuleNames[] = {{TauRule::kBoredom, "boredom"},
                                                         {TauRule::kConstant, "constant"}};
constexpr std::span<const core::Named<TauRule>> choices(TauRule) { return kTauRuleNames; }

struct ComparisonParams {
  double rate = 0.01;                    ///< b and s are exponential means with this rate
  double dead_zone = 0.1;                ///< r = 0 while |interest - b| <= dead_zone * s
  TauRule tau_rule = TauRule::kBoredom;  ///< how tau is set
  double tau = 0.0;                      ///< the constant tau of tau_rule "constant"
};

/// The scalar route's config keys (`signal.comparison_*`).
template <class V>
void visit_keys(ComparisonParams& p, core::Keys<V>& v) {
  v.key("signal.comparison_rate", p.rate,
        "scalar route: rate of the running baseline and spread of the interest", core::closed(0, 1));
  v.key("signal.comparison_dead_zone", p.dead_zone,
        "scalar route: r = 0 while |interest - baseline| <= this x spread", core::closed(0, 1000));
  v.key("signal.comparison_tau_rule", p.tau_rule,
        "scalar route's tau: " + core::names_of(choices(p.tau_rule)) +
            " (boredom: 100 when no cell of E_t exceeds signal.error_threshold, else 0)");
  v.key("signal.comparison_tau", p.tau, "scalar route: tau when signal.comparison_tau_rule is \"constant\"",
        core::closed(0, 100));
}

/// Reinforcement comparison and the boredom rule, remembering b and s across legs.
class ScalarRoute {
 public:
  /// `error_threshold`: a cell of E_t above it is something left to learn (compared in float, as the map
  /// route compares).
  ScalarRoute(const ComparisonParams& params, float error_threshold);

  /// r from `interest` against b and s (then b and s move toward it), tau from the error map `e`.
  /// The first interest ever seen only sets b (r = 0).
  Feedback follow(double interest, std::span<const float> e);
  /// A step that gives no reinforcement (r = 0) and leaves b and s alone: tau still follows the rule.
  Feedback hold(double interest, std::span<const float> e) const;

  double baseline() const { return baseline_; }
  double spread() const { return spread_; }
  bool started() const { return started_; }

  void save(core::ByteWriter& out) const;
  std::string restore(core::ByteReader& in);

 private:
  double temperature(std::span<const float> e) const;

  ComparisonParams params_;
  bool constant_tau_;
  float error_threshold_;
  bool started_ = false;
  double baseline_ = 0.0;
  double spread_ = 0.0;
};

/// A scalar-route signal whose interest is one function of what it sees (prediction-error, external-score):
/// E_t as its map, the interest through a ScalarRoute, the route's state as its own. `name` must outlive it.
std::unique_ptr<Signal> make_scalar_signal(std::string_view name, double (*interest)(const SignalInput&),
                                           float error_threshold, const ComparisonParams& params);

}  // namespace autotelic::learn
