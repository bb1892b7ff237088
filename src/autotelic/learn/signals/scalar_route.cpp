#include "autotelic/learn/signals/scalar_route.hpp"

#include <cmath>
#include <cstdint>

namespace autotelic::learn {

ScalarRoute::ScalarRoute(const ComparisonParams& params, float error_threshold)
    : params_(params),
      constant_tau_(params.tau_rule == TauRule::kConstant),
      error_threshold_(error_threshold) {}

double ScalarRoute::temperature(std::span<const float> e) const {
  if (constant_tau_) return params_.tau;
  for (float v : e) {
    if (v > error_threshold_) return 0.0;  // something in view is still unpredicted
  }
  return 100.0;  // nothing left to learn in view: explore (the paper's boredom)
}

Feedback ScalarRoute::follow(double interest, std::span<const float> e) {
  Feedback fb;
  fb.interest = interest;
  fb.tau = temperature(e);
  if (!started_) {
    started_ = true;
    baseline_ = interest;
    spread_ = 0.0;
    return fb;
  }
  const double deviation = interest - baseline_;
  const double band = params_.dead_zone * spread_;
  fb.r = deviation > band ? 1 : deviation < -band ? -1 : 0;
  baseline_ += params_.rate * deviation;
  spread_ += params_.rate * (std::abs(deviation) - spread_);
  return fb;
}

Feedback ScalarRoute::hold(double interest, std::span<const float> e) const {
  Feedback fb;
  fb.interest = interest;
  fb.tau = temperature(e);
  return fb;
}

void ScalarRoute::save(core::ByteWriter& out) const {
  out.put<std::uint8_t>(started_ ? 1 : 0);
  out.put(baseline_);
  out.put(spread_);
}

std::string ScalarRoute::restore(core::ByteReader& in) {
  std::uint8_t started = 0;
  double b = 0.0, s = 0.0;
  if (!in.get(started) || !in.get(b) || !in.get(s)) return "truncated reinforcement comparison";
  if (started > 1 || !std::isfinite(b) || !std::isfinite(s) || s < 0.0) return "bad reinforcement comparison";
  started_ = started == 1;
  baseline_ = b;
  spread_ = s;
  return "";
}

namespace {

class FunctionSignal final : public Signal {
 public:
  FunctionSignal(std::string_view name, double (*interest)(const SignalInput&), float error_threshold,
                 const ComparisonParams& params)
      : name_(name), interest_(interest), route_(params, error_threshold), threshold_(error_threshold) {}

  void reset() override {}  // the baseline spans legs

  Feedback step(const SignalInput& in, std::span<float> map) override {
    error_map(in, map);                        // step 2: E_t
    return route_.follow(interest_(in), map);  // step 3: the interest against the baseline
  }

  std::string_view name() const override { return name_; }
  MapInfo map_info() const override { return {MapKind::kError, threshold_}; }
  Route route() const override { return Route::kScalar; }
  void save(core::ByteWriter& out) const override { route_.save(out); }
  std::string restore(core::ByteReader& in) override { return route_.restore(in); }

 private:
  std::string_view name_;
  double (*interest_)(const SignalInput&);
  ScalarRoute route_;
  float threshold_;  ///< the boredom rule's: a cell of E_t above it is left to learn
};

}  // namespace

std::unique_ptr<Signal> make_scalar_signal(std::string_view name, double (*interest)(const SignalInput&),
                                           float error_threshold, const ComparisonParams& params) {
  return std::make_unique<FunctionSignal>(name, interest, error_threshold, params);
}

}  // namespace autotelic::learn
