#pragma once
// The actor-critic's pieces on the paper's SRN (docs/how-to/learners.md): a Bernoulli policy over the Mout
// units (8, or 16 on a mobile robot) [Williams 1992, Bernoulli-logistic units], the gradient of ln pi through
// the motor pass, a linear value unit V on the motor pass's hidden layer, the eligibility traces of both and
// their TD(lambda) update [Sutton & Barto 2018, section 13.5, actor-critic with eligibility traces]; the
// running spread that scales a scalar signal's interest into a reward is learn/reward.hpp's.
// agent/actor_critic.cpp puts them together.
//
// Gradients are the exact derivatives of the logistic units (no flat spot: that is conx's backprop, not a
// gradient), in float, in fixed loop orders (the same bits on every build, as srn.hpp). The actor's weights
// are those of the motor pass: S->H, C->H, the hidden bias, H->Mout and Mout's bias; the critic's are only
// its own, H->V and V's bias (a linear critic on the features the actor and the predictor shape).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/choices.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/crbp.hpp"
#include "autotelic/learn/reward.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::learn {

/// How the actor's Bernoulli units draw their bits.
enum class AcSampling {
  kUnit,  ///< unit k draws 1 with probability o_k (Ackley & Littman's biased coin; tau unused)
  kTau,   ///< with CRBP's probability at the signal's tau; tau 0 is the steepest sigmoid (alpha_max)
};

/// The actor-critic's constants (the config's `ac.*` keys). Defaults chosen on the external tasks only
/// (docs/beyond.md, the sanity gate), then held fixed for every internal signal.
struct ActorCriticParams {
  double gamma = 0.9;        ///< discount of the return
  double lambda = 0.5;       ///< trace decay: the traces fall by gamma * lambda per step
  float eta_actor = 0.001f;  ///< the actor's step along delta * its trace (0: the motor-learning-off control)
  float eta_critic = 0.01f;  ///< the critic's step along delta * its trace
  double entropy = 0.0;      ///< weight of the policy's entropy bonus (an ascent of eta_actor * entropy * dH)
  RewardNorm reward_norm = RewardNorm::kStd;  ///< scalar route: how the interest becomes the reward
  double reward_rate = 0.01;                  ///< rate of the running mean and variance of the interest
  AcSampling sampling = AcSampling::kUnit;    ///< how the bits are drawn
};

/// Their names in configs (`ac.sampling`, `ac.reward_norm`).
inline constexpr core::Named<AcSampling> kAcSamplingNames[] = {{AcSampling::kUnit, "unit"},
                                                               {AcSampling::kTau, "tau"}};
constexpr std::span<const core::Named<AcSampling>> choices(AcSampling) { return kAcSamplingNames; }

/// One eligibility trace per weight: the actor's (the motor pass's weights) and the critic's (V's). Sized
/// like the network's tensors, storage order the same.
///
/// The S->H traces are kept by row (one row per pixel). The camera image is mostly background, so most rows
/// gain nothing on most steps and only fall by gamma lambda. A row is live from the step its pixel is nonzero
/// until (gamma lambda)^age drops below kTraceCutoff; then it is set to 0 and left out of the update (a
/// truncated trace). The updates left out sum to about kTraceCutoff / (1 - gamma lambda)^2 of one step's
/// gradient: below the weights' float rounding at the defaults (gamma lambda = 0.45), an approximation as
/// gamma lambda nears 1. Rows never live since the leg start are exactly 0.
struct Traces {
  std::vector<float> w_s_h, w_c_h, b_h, w_h_mout, b_mout;  ///< actor
  std::vector<float> w_h_v, b_v;                           ///< critic
  std::vector<int> row_age;    ///< per S row: steps since its pixel was last nonzero, or -1 (the row is 0)
  std::vector<int> live_rows;  ///< the S rows whose age is >= 0, in no particular order
};

/// A live S row is cut (set to 0) once (gamma lambda)^age is below this.
inline constexpr double kTraceCutoff = 1e-8;

/// Zero traces for a network of these sizes (`params.value` must be 1).
Traces make_traces(const SrnParams& params);

/// Sets every trace to 0 (a leg starts).
void clear_traces(Traces& z);

/// V(S, C) of the last motor pass: b_v + sum over hidden units j, increasing, of w_h_v[j] * h_j.
float value_of(const Srn& net);

/// The policy's probability that each motor bit is 1, from the last motor pass's Mout activations: o_k
/// (kUnit), or 1 / (1 + exp(-alpha (o_k - 0.5))) with alpha = crbp_alpha(tau), alpha_max at tau 0 (kTau).
void bit_probabilities(AcSampling sampling, const CrbpParams& crbp, double tau,
                       std::span<const float> motor_out, std::span<float> probs);

/// Draws the bits (0.0f or 1.0f): bit k is 1 when a uniform from `motor` is below probs[k]. One uniform per
/// bit, in bit order.
void sample_bits(std::span<const float> probs, core::Rng& motor, std::span<float> bits);

/// ln pi(bits) = sum over k of bits_k ln p_k + (1 - bits_k) ln(1 - p_k), in double.
double log_probability(std::span<const float> probs, std::span<const float> bits);

/// H(pi) = -sum over k of p_k ln p_k + (1 - p_k) ln(1 - p_k), nats, in double.
double entropy(std::span<const float> probs);

/// d ln pi(bits) / d net_k at each Mout unit's net input: (bits_k - o_k) for kUnit;
/// alpha (bits_k - p_k) o_k (1 - o_k) for kTau.
void log_probability_gradient(AcSampling sampling, const CrbpParams& crbp, double tau,
                              std::span<const float> motor_out, std::span<const float> probs,
                              std::span<const float> bits, std::span<float> grad);

/// d H(pi) / d net_k at each Mout unit's net input.
void entropy_gradient(AcSampling sampling, const CrbpParams& crbp, double tau,
                      std::span<const float> motor_out, std::span<const float> probs, std::span<float> grad);

/// Adds to the actor's traces the gradient, through the last motor pass on (s, c), of a function whose
/// gradient at Mout's net inputs is `unit_grad`. Uses net.delta_hidden as scratch; changes no weight.
void add_motor_gradient(Srn& net, std::span<const float> s, std::span<const float> c,
                        std::span<const float> unit_grad, Traces& z);

/// Adds to `grad` (tensors of the motor pass's shape) the gradient, through the last motor pass on (s, c),
/// of a function whose gradient is `unit_grad` at Mout's net inputs and `value_grad` at V, through the
/// shared hidden layer (PPO's srn policy: the actor's and the value's losses on one network). Uses
/// net.delta_hidden as scratch; changes no weight.
void add_policy_gradient(Srn& net, std::span<const float> s, std::span<const float> c,
                         std::span<const float> unit_grad, float value_grad, SrnTensors& grad);

/// Adds dV / dw of the last motor pass to the critic's traces: h_j for w_h_v, 1 for b_v.
void add_value_gradient(const Srn& net, Traces& z);

/// Steps the weights along that same gradient at once, `eta` times (the entropy bonus, which has no
/// trace). Changes the motor pass's weights; bumps weight_version.
void ascend_motor_gradient(Srn& net, std::span<const float> s, std::span<const float> c,
                           std::span<const float> unit_grad, float eta);

/// The TD(lambda) update: every actor weight += actor_step * its trace, every critic weight +=
/// critic_step * its trace, then every trace *= decay (gamma * lambda). Bumps weight_version when a weight
/// was stepped (a step of 0 leaves those weights alone).
void apply_traces(Srn& net, Traces& z, float actor_step, float critic_step, float decay);

/// Appends the traces and the reward scale (a checkpoint's part of the actor-critic).
void save_actor_critic(const Traces& z, const RewardScale& scale, core::ByteWriter& out);

/// Restores what save_actor_critic wrote into traces of the same sizes; "" or what is wrong.
std::string restore_actor_critic(Traces& z, RewardScale& scale, core::ByteReader& in);

}  // namespace autotelic::learn
