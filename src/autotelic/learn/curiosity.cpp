#include "autotelic/learn/curiosity.hpp"

#include <algorithm>

#include "autotelic/core/check.hpp"
#include "autotelic/learn/forward_model.hpp"
#include "autotelic/learn/signals/prediction_error.hpp"

namespace autotelic::learn {

Curiosity make_curiosity(const SrnParams& network, float eta_predict, const SignalParams& signal,
                         std::span<const CuriosityTerm> terms, std::uint64_t seed,
                         const core::BankLayout& banks) {
  AUTOTELIC_ASSERT(banks.banks.empty() ||
                   (banks.s_size == network.state && banks.p_size == network.prediction));
  Curiosity cur;
  cur.banks = banks;
  SrnParams shape = network;
  shape.value = 0;
  core::Rng init(seed, core::Stream::kNetworkInit);
  cur.net = make_srn(shape, init);
  cur.eta_predict = eta_predict;
  for (const CuriosityTerm& t : terms) {
    std::unique_ptr<Signal> s = make_signal(t.signal, signal, seed);
    AUTOTELIC_ASSERT(s != nullptr);  // the caller checked the names
    cur.signals.push_back(std::move(s));
    cur.weights.push_back(t.weight);
  }
  cur.part_reward.assign(terms.size(), 0.0);
  cur.scales.assign(terms.size(), RewardScale{});
  cur.c.assign(shape.context, kContextReset);
  cur.s_prev.assign(shape.state, 0.0f);
  if (!banks.p_is_s()) {
    cur.s_prev_p.assign(shape.prediction, 0.0f);
    cur.s_next_p.assign(shape.prediction, 0.0f);
  }
  cur.error.assign(shape.prediction, 0.0f);
  cur.map.assign(shape.prediction, 0.0f);
  return cur;
}

void begin_trial_curiosity(Curiosity& cur) {
  for (auto& s : cur.signals) s->begin_trial();
}

void begin_leg_curiosity(Curiosity& cur) {
  std::fill(cur.c.begin(), cur.c.end(), kContextReset);
  std::fill(cur.error.begin(), cur.error.end(), 0.0f);
  cur.predicted = false;
  for (auto& s : cur.signals) s->reset();
}

void predict(Curiosity& cur, std::span<const float> min, int level, std::span<const float> s) {
  AUTOTELIC_ASSERT(s.size() == cur.s_prev.size());
  AUTOTELIC_ASSERT(min.size() == static_cast<std::size_t>(cur.net.params.motor_in));
  std::copy(s.begin(), s.end(), cur.s_prev.begin());
  in_prediction_layout(cur.banks, s, cur.s_prev_p);
  // step 8: P_t from M_t, S_t, C_t (Mout disabled)
  predict_forward(cur.net, min, cur.s_prev, cur.c);
  std::copy(min.begin(), min.end(), cur.min_prev.begin());
  cur.level_prev = level;
  cur.predicted = true;
}

CuriosityStep observe(Curiosity& cur, std::span<const float> s_next, double external_score,
                      double wellbeing) {
  CuriosityStep out;
  std::fill(cur.part_reward.begin(), cur.part_reward.end(), 0.0);
  if (!cur.predicted) return out;
  out.compared = true;
  // S_(t+1) and S_t in P's layout: themselves with the camera alone, else their predicted banks gathered.
  const std::span<const float> target = in_prediction_layout(cur.banks, s_next, cur.s_next_p);
  const std::span<const float> s_prev =
      cur.s_prev_p.empty() ? std::span<const float>(cur.s_prev) : cur.s_prev_p;
  AUTOTELIC_ASSERT(target.size() == cur.net.prediction.size());
  const std::span<const float> p = cur.net.prediction;
  out.tss = squared_error(target, p);
  prediction_error_map(target, p, cur.error);
  // steps 2 and 3: each part's signal compares S_(t+1) with P_t
  SignalInput in{target, p, s_prev, cur.level_prev, external_score};
  in.banks = &cur.banks;
  in.wellbeing = wellbeing;
  for (std::size_t k = 0; k < cur.signals.size(); ++k) {
    const Feedback fb = cur.signals[k]->step(in, cur.map);
    const double r = signal_reward(cur.signals[k]->route(), fb, cur.scaling, cur.scale_params, cur.scales[k]);
    cur.part_reward[k] = r;
    out.reward += cur.weights[k] * r;
    out.interest += cur.weights[k] * fb.interest;
  }
  // step 6: the pass of M_t, S_t, C_t toward S_(t+1) (its forward pass is predict's); C_(t+1) = its hidden
  const std::span<const float> min(cur.min_prev.data(), static_cast<std::size_t>(cur.net.params.motor_in));
  train_prediction(cur.net, min, cur.s_prev, cur.c, target, cur.eta_predict, cur.c);
  cur.predicted = false;
  return out;
}

}  // namespace autotelic::learn
