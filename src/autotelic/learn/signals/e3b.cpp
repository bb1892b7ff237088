#include "autotelic/learn/signals/e3b.hpp"

#include <cmath>
#include <cstdint>
#include <utility>

#include "autotelic/core/check.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {

namespace {

std::size_t n(int a) { return static_cast<std::size_t>(a); }

// u = C^-1 phi, each row's sum in increasing column order.
void solve(EllipticalBonus& b, std::span<const float> phi) {
  AUTOTELIC_ASSERT(static_cast<int>(phi.size()) == b.dim);
  const std::size_t d = n(b.dim);
  for (std::size_t i = 0; i < d; ++i) {
    const double* row = &b.c_inv[i * d];
    double s = 0.0;
    for (std::size_t j = 0; j < d; ++j) s += row[j] * static_cast<double>(phi[j]);
    b.u[i] = s;
  }
}

}  // namespace

EllipticalBonus make_elliptical_bonus(int dim, double ridge) {
  AUTOTELIC_ASSERT(dim >= 1 && ridge > 0.0);
  EllipticalBonus b;
  b.dim = dim;
  b.ridge = ridge;
  b.c_inv.assign(n(dim) * n(dim), 0.0);
  b.u.assign(n(dim), 0.0);
  elliptical_reset(b);
  return b;
}

void elliptical_reset(EllipticalBonus& b) {
  const std::size_t d = n(b.dim);
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = 0; j < d; ++j) b.c_inv[i * d + j] = i == j ? 1.0 / b.ridge : 0.0;
  }
}

double elliptical_bonus(EllipticalBonus& b, std::span<const float> phi) {
  solve(b, phi);
  double s = 0.0;
  for (std::size_t i = 0; i < phi.size(); ++i) s += static_cast<double>(phi[i]) * b.u[i];
  return s;
}

double elliptical_add(EllipticalBonus& b, std::span<const float> phi) {
  const double bonus = elliptical_bonus(b, phi);  // phi^T C^-1 phi, with u = C^-1 phi
  const double denom = 1.0 + bonus;
  const std::size_t d = n(b.dim);
  // u_i u_j = u_j u_i, so C^-1 stays exactly symmetric.
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = 0; j < d; ++j) b.c_inv[i * d + j] -= b.u[i] * b.u[j] / denom;
  }
  return bonus;
}

void save_elliptical(const EllipticalBonus& b, core::ByteWriter& out) {
  out.put<std::int32_t>(b.dim);
  for (double v : b.c_inv) out.put(v);
}

std::string restore_elliptical(EllipticalBonus& b, core::ByteReader& in) {
  std::int32_t dim = 0;
  if (!in.get(dim)) return "truncated e3b covariance size";
  if (dim != b.dim) return "e3b covariance of another size";
  std::vector<double> c(b.c_inv.size());
  for (double& v : c) {
    if (!in.get(v)) return "truncated e3b covariance";
    if (!std::isfinite(v)) return "non-finite e3b covariance";
  }
  b.c_inv = std::move(c);
  return "";
}

namespace {

class E3bSignal final : public Signal {
 public:
  E3bSignal(const CentroidParams& centroid, const IcmSignalParams& icm, const E3bSignalParams& params,
            const ComparisonParams& comparison, std::uint64_t seed)
      : route_(comparison, static_cast<float>(centroid.error_threshold)),
        threshold_(static_cast<float>(centroid.error_threshold)),
        net_(make(icm.net, seed)),
        bonus_(make_elliptical_bonus(icm.net.features, params.ridge)) {}

  void reset() override {}  // C spans the trial's legs; the networks and the baseline span trials
  void begin_trial() override { elliptical_reset(bonus_); }

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);  // step 2: E_t, for the boredom rule and the pictures
    // Step 3: the networks learn the transition; phi(S_t), taken before their update, against this trial's
    // earlier features gives the bonus, then joins them.
    icm_observe(net_, in.s_prev, in.level_prev, in.s);
    const double interest = elliptical_add(bonus_, net_.phi);
    return route_.follow(interest, map);
  }

  std::string_view name() const override { return "e3b"; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override {
    route_.save(out);
    save_icm(net_, out);
    save_elliptical(bonus_, out);
  }
  std::string restore(core::ByteReader& in) override {
    ScalarRoute route = route_;  // all or nothing
    IcmNet net = net_;
    if (std::string e = route.restore(in); !e.empty()) return e;
    if (std::string e = restore_icm(net, in); !e.empty()) return e;
    if (std::string e = restore_elliptical(bonus_, in); !e.empty()) return e;
    route_ = route;
    net_ = std::move(net);
    return "";
  }

 private:
  static IcmNet make(const IcmParams& params, std::uint64_t seed) {
    core::Rng init(seed, core::Stream::kE3b);
    return make_icm(params, init);
  }

  ScalarRoute route_;
  float threshold_;
  IcmNet net_;
  EllipticalBonus bonus_;
};

}  // namespace

std::unique_ptr<Signal> make_e3b_signal(const CentroidParams& centroid, const IcmSignalParams& icm,
                                        const E3bSignalParams& params, const ComparisonParams& comparison,
                                        std::uint64_t seed) {
  return std::make_unique<E3bSignal>(centroid, icm, params, comparison, seed);
}

}  // namespace autotelic::learn
