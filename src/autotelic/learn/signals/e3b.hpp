#pragma once
// "e3b" (docs/how-to/signals.md; the scalar route): exploration via elliptical episodic bonuses (Henaff et
// al. 2022). Its own ICM networks (learn/icm_net.hpp, trained on each transition as icm trains them) give
// the features phi_t = phi(S_t); interest_t = phi_t^T C^-1 phi_t with C = ridge I + the sum of phi phi^T
// over the trial's earlier steps, so a view unlike anything of this trial, in the directions the encoder
// cares about, is interesting, and one seen n times gets |phi|^2 / (ridge + n |phi|^2). begin_trial() at a
// trial start forgets C (the episode is the trial, as the env's); the networks and the baseline span trials.
// Reinforcement comparison turns the interest into r, the boredom rule gives tau.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/learn/signals/centroid_rule.hpp"
#include "autotelic/learn/signals/icm.hpp"
#include "autotelic/learn/signals/scalar_route.hpp"

namespace autotelic::learn {

/// e3b's own constant; its networks take the ICM keys (IcmSignalParams).
struct E3bSignalParams {
  /// C's start, ridge I [Henaff et al. 2022]: a fresh feature's bonus is |phi|^2 / ridge
  double ridge = 0.1;
};

/// e3b's config key (`signal.e3b_ridge`).
template <class V>
void visit_keys(E3bSignalParams& p, core::Keys<V>& v) {
  v.key("signal.e3b_ridge", p.ridge,
        "e3b: C starts as this x I, so a feature new to the trial has bonus |phi|^2 / ridge",
        core::open_low(0, 1e6));
}

/// The elliptical bonus's state: C^-1 for C = ridge I + sum of phi phi^T over the vectors added since the
/// last reset, kept by Sherman-Morrison rank-1 updates in double.
struct EllipticalBonus {
  int dim = 0;
  double ridge = 0.1;
  std::vector<double> c_inv;  ///< dim x dim, row-major; symmetric
  std::vector<double> u;      ///< dim: scratch, C^-1 phi
};

/// A bonus over `dim`-vectors with C = ridge I (ridge > 0).
EllipticalBonus make_elliptical_bonus(int dim, double ridge);

/// C = ridge I again (C^-1 = I / ridge): every vector added is forgotten.
void elliptical_reset(EllipticalBonus& b);

/// phi^T C^-1 phi (dim values), in double: sum over i, increasing, of phi_i (sum over j, increasing, of
/// C^-1[i][j] phi_j). Changes nothing but the scratch.
double elliptical_bonus(EllipticalBonus& b, std::span<const float> phi);

/// C <- C + phi phi^T: with u = C^-1 phi, C^-1 <- C^-1 - u u^T / (1 + phi^T u) (Sherman-Morrison). Returns
/// phi's bonus before it joined (elliptical_bonus's, from the same u).
double elliptical_add(EllipticalBonus& b, std::span<const float> phi);

/// Appends dim and C^-1.
void save_elliptical(const EllipticalBonus& b, core::ByteWriter& out);

/// Reads what save_elliptical wrote into `b`, made with the same dim: "" or what is wrong (`b` then
/// unchanged).
std::string restore_elliptical(EllipticalBonus& b, core::ByteReader& in);

/// The networks start from run seed `seed`'s e3b stream (core::Stream::kE3b).
std::unique_ptr<Signal> make_e3b_signal(const CentroidParams& centroid, const IcmSignalParams& icm,
                                        const E3bSignalParams& params, const ComparisonParams& comparison,
                                        std::uint64_t seed);

}  // namespace autotelic::learn
