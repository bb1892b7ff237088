#include "autotelic/learn/ppo.hpp"

#include <algorithm>
#include <cmath>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {
namespace {

constexpr double kProbFloor = 1e-12;

std::size_t n(int a) { return static_cast<std::size_t>(a); }

// The first `values` floats of `v`, written or read.
void put_prefix(core::ByteWriter& out, const std::vector<float>& v, std::size_t values) {
  for (std::size_t i = 0; i < values; ++i) out.put(v[i]);
}
bool get_prefix(core::ByteReader& in, std::vector<float>& v, std::size_t values) {
  for (std::size_t i = 0; i < values; ++i) {
    if (!in.get(v[i]) || !std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

Adam make_adam(std::size_t size) {
  Adam a;
  a.m.assign(size, 0.0f);
  a.v.assign(size, 0.0f);
  return a;
}

void zero_gradients(std::span<const TensorAndGrad> tensors) {
  for (const TensorAndGrad& t : tensors) std::fill(t.grad.begin(), t.grad.end(), 0.0f);
}

double gradient_norm(std::span<const TensorAndGrad> tensors) {
  double sum = 0.0;
  for (const TensorAndGrad& t : tensors) {
    for (float g : t.grad) sum += static_cast<double>(g) * g;
  }
  return std::sqrt(sum);
}

double clip_gradients(std::span<const TensorAndGrad> tensors, double max_norm) {
  const double norm = gradient_norm(tensors);
  if (norm > max_norm) {
    const auto scale = static_cast<float>(max_norm / (norm + 1e-6));
    for (const TensorAndGrad& t : tensors) {
      for (float& g : t.grad) g *= scale;
    }
  }
  return norm;
}

void adam_step(std::span<const TensorAndGrad> tensors, Adam& adam, double lr, const AdamParams& p) {
  ++adam.steps;
  const double t = static_cast<double>(adam.steps);
  const double c1 = 1.0 - std::pow(p.beta1, t), c2 = 1.0 - std::pow(p.beta2, t);
  const auto b1 = static_cast<float>(p.beta1), b2 = static_cast<float>(p.beta2);
  std::size_t at = 0;
  for (const TensorAndGrad& x : tensors) {
    AUTOTELIC_ASSERT(x.value.size() == x.grad.size() && at + x.value.size() <= adam.m.size());
    for (std::size_t i = 0; i < x.value.size(); ++i, ++at) {
      const float g = x.grad[i];
      adam.m[at] = b1 * adam.m[at] + (1.0f - b1) * g;
      adam.v[at] = b2 * adam.v[at] + (1.0f - b2) * (g * g);
      const double step = lr * (adam.m[at] / c1) / (std::sqrt(adam.v[at] / c2) + p.eps);
      x.value[i] = static_cast<float>(x.value[i] - step);
    }
  }
  AUTOTELIC_ASSERT(at == adam.m.size());
}

void gae(std::span<const float> rewards, std::span<const float> values, double next_value, double gamma,
         double lambda, std::span<float> advantages, std::span<float> returns) {
  const std::size_t count = rewards.size();
  AUTOTELIC_ASSERT(values.size() >= count && advantages.size() >= count && returns.size() >= count);
  double next = next_value, running = 0.0;
  for (std::size_t k = count; k-- > 0;) {
    const double delta = rewards[k] + gamma * next - values[k];
    running = delta + gamma * lambda * running;
    advantages[k] = static_cast<float>(running);
    returns[k] = static_cast<float>(running + values[k]);
    next = values[k];
  }
}

Surrogate clipped_surrogate(double new_logp, double old_logp, double advantage, double clip) {
  Surrogate s;
  const double log_ratio = new_logp - old_logp;
  s.ratio = std::exp(log_ratio);
  const double clipped = std::clamp(s.ratio, 1.0 - clip, 1.0 + clip);
  const double unclipped_loss = -advantage * s.ratio, clipped_loss = -advantage * clipped;
  // The loss is the larger of the two (the min of the objectives); where the clipped term is the larger,
  // the ratio is clipped and the loss does not depend on it.
  if (unclipped_loss >= clipped_loss) {
    s.loss = unclipped_loss;
    s.d_logp = -advantage * s.ratio;  // d(-A r)/d ln r
  } else {
    s.loss = clipped_loss;
    s.d_logp = 0.0;
  }
  s.approx_kl = (s.ratio - 1.0) - log_ratio;
  s.clipped = std::abs(s.ratio - 1.0) > clip;
  return s;
}

void softmax(std::span<const float> logits, std::span<float> probs) {
  AUTOTELIC_ASSERT(probs.size() == logits.size() && !logits.empty());
  const float top = *std::max_element(logits.begin(), logits.end());
  double sum = 0.0;
  for (float l : logits) sum += std::exp(static_cast<double>(l) - top);
  for (std::size_t i = 0; i < logits.size(); ++i)
    probs[i] = static_cast<float>(std::exp(static_cast<double>(logits[i]) - top) / sum);
}

int sample_category(std::span<const float> probs, core::Rng& rng) {
  const double u = rng.uniform();
  double cumulative = 0.0;
  int last = 0;
  for (std::size_t k = 0; k < probs.size(); ++k) {
    if (probs[k] <= 0.0f) continue;
    last = static_cast<int>(k);
    cumulative += probs[k];
    if (u < cumulative) return last;
  }
  return last;
}

double log_category(std::span<const float> probs, int k) {
  return std::log(std::max(static_cast<double>(probs[n(k)]), kProbFloor));
}

double category_entropy(std::span<const float> probs) {
  double h = 0.0;
  for (float p : probs) h -= p * std::log(std::max(static_cast<double>(p), kProbFloor));
  return h;
}

void category_gradient(std::span<const float> probs, int k, double d_logp, double d_entropy,
                       std::span<float> grad) {
  AUTOTELIC_ASSERT(grad.size() == probs.size());
  const double h = category_entropy(probs);
  for (std::size_t i = 0; i < probs.size(); ++i) {
    const double p = probs[i];
    const double lp = std::log(std::max(p, kProbFloor));
    grad[i] =
        static_cast<float>(d_logp * ((static_cast<int>(i) == k ? 1.0 : 0.0) - p) - d_entropy * p * (lp + h));
  }
}

Rollout make_rollout(int capacity, int x_size, int c_size, int action_size) {
  AUTOTELIC_ASSERT(capacity >= 1 && x_size >= 1 && c_size >= 0 && action_size >= 1);
  Rollout r;
  r.capacity = capacity;
  r.x_size = x_size;
  r.c_size = c_size;
  r.action_size = action_size;
  r.x.assign(n(capacity) * n(x_size), 0.0f);
  r.c.assign(n(capacity) * n(c_size), 0.0f);
  r.action.assign(n(capacity) * n(action_size), 0.0f);
  for (std::vector<float>* v : {&r.logp, &r.value, &r.reward, &r.advantage, &r.ret})
    v->assign(n(capacity), 0.0f);
  r.order.assign(n(capacity), 0);
  return r;
}

void shuffle_order(Rollout& r, core::Rng& rng) {
  for (int i = 0; i < r.capacity; ++i) r.order[n(i)] = i;
  for (int i = r.capacity - 1; i > 0; --i) {
    const int j = static_cast<int>(rng.uniform() * (i + 1));
    std::swap(r.order[n(i)], r.order[n(std::min(j, i))]);
  }
}

void save_rollout(const Rollout& r, core::ByteWriter& out) {
  out.put<std::int32_t>(r.count);
  out.put<std::uint8_t>(r.reward_pending ? 1 : 0);
  const std::size_t k = n(r.count);
  put_prefix(out, r.x, k * n(r.x_size));
  put_prefix(out, r.c, k * n(r.c_size));
  put_prefix(out, r.action, k * n(r.action_size));
  put_prefix(out, r.logp, k);
  put_prefix(out, r.value, k);
  put_prefix(out, r.reward, k);
}

std::string restore_rollout(Rollout& r, core::ByteReader& in) {
  std::int32_t count = 0;
  std::uint8_t pending = 0;
  if (!in.get(count) || !in.get(pending)) return "truncated PPO rollout";
  if (count < 0 || count > r.capacity || pending > 1 || (pending == 1 && count == 0))
    return "bad PPO rollout count " + std::to_string(count) + " (the rollout holds " +
           std::to_string(r.capacity) + ")";
  const std::size_t k = n(count);
  if (!get_prefix(in, r.x, k * n(r.x_size)) || !get_prefix(in, r.c, k * n(r.c_size)) ||
      !get_prefix(in, r.action, k * n(r.action_size)) || !get_prefix(in, r.logp, k) ||
      !get_prefix(in, r.value, k) || !get_prefix(in, r.reward, k))
    return "truncated or non-finite PPO rollout";
  r.count = count;
  r.reward_pending = pending == 1;
  return "";
}

void save_adam(const Adam& a, core::ByteWriter& out) {
  out.put<std::int64_t>(a.steps);
  out.put_floats(a.m);
  out.put_floats(a.v);
}

std::string restore_adam(Adam& a, core::ByteReader& in) {
  std::int64_t steps = 0;
  if (!in.get(steps) || !in.get_floats(a.m) || !in.get_floats(a.v)) return "truncated Adam state";
  if (steps < 0) return "bad Adam step count";
  for (float v : a.v) {
    if (!(v >= 0.0f) || !std::isfinite(v)) return "bad Adam second moment";
  }
  for (float m : a.m) {
    if (!std::isfinite(m)) return "non-finite Adam first moment";
  }
  a.steps = steps;
  return "";
}

}  // namespace autotelic::learn
