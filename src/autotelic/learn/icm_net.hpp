#pragma once
// The intrinsic curiosity module's networks (Pathak et al. 2017; docs/how-to/signals.md, `icm`): an encoder
// phi (the image -> `features` units), an inverse model (phi_(t-1), phi_t -> the motor level taken between
// them, softmax cross-entropy) and a forward model (phi_(t-1), the level one-hot -> phi_t, squared error).
// The encoder learns from the inverse loss alone, so its features keep what the robot's action changes and
// may drop what it cannot affect; the forward model learns on the features as constants. The `icm` signal's
// interest is the forward model's error; `e3b`, `episodic` and `ride` read the features (learn/signals/).
//
// Each of the three is an Mlp (learn/mlp.hpp: two tanh layers of `hidden` units, a linear output), trained by
// plain SGD, one transition per step. Every buffer is sized in make_icm; no per-step function allocates.
// The softmax takes std::exp and std::log (as PPO's heads do): the bits are those of the C library's maths.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/learn/mlp.hpp"

namespace autotelic::learn {

/// The networks' sizes and training constants (keys `signal.icm_*`, learn/signals/icm.hpp). The rate and
/// the hidden units were chosen on a task whose answer is known: naming the level taken on the paper
/// learner's transitions (run seed 3, the first 80 of 100 trials), each predicted before the networks learn
/// it. Of those with something in view in S_(t-1), rate 0.01 names 72% in one pass (the commonest level
/// alone: 22%), 0.003 57%, 0.001 41%; 0.03 names 75%, but on the last 20 trials its forward error is 3.6
/// times 0.01's and its accuracy half. 64 hidden units did no better than 32.
struct IcmParams {
  int inputs = 400;    ///< the 40 x 10 camera image
  int features = 32;   ///< phi's units
  int hidden = 32;     ///< each network's hidden units per layer
  int actions = 9;     ///< the motor levels 0..8 (the inverse model's classes)
  float rate = 0.01f;  ///< SGD step of all three networks
  double beta = 0.2;   ///< the loss (1 - beta) L_inverse + beta L_forward [Pathak et al. 2017]
};

/// The three networks, their gradients and the last transition's values.
struct IcmNet {
  IcmParams params;
  Mlp encoder;  ///< inputs -> features
  Mlp inverse;  ///< 2 features -> actions (logits)
  Mlp forward;  ///< features + actions -> features
  MlpTensors encoder_grad, inverse_grad, forward_grad;

  std::vector<float> phi_prev;  ///< features: phi(S_(t-1)) of the last icm_observe
  std::vector<float> phi;       ///< features: phi(S_t) of the last icm_observe, before its update
  // Scratch, sized once.
  std::vector<float> prev_h1;       ///< hidden: the encoder's first layer on S_(t-1), for its backward
  std::vector<float> prev_h2;       ///< hidden: its second layer on S_(t-1)
  std::vector<float> inverse_in;    ///< 2 features
  std::vector<float> forward_in;    ///< features + actions
  std::vector<float> probs;         ///< actions: the inverse model's softmax
  std::vector<float> d_logits;      ///< actions: (1 - beta) dL_inverse/dlogit
  std::vector<float> d_forward;     ///< features: beta dL_forward/df
  std::vector<float> d_inverse_in;  ///< 2 features: (1 - beta) dL_inverse/d(phi_prev, phi), the encoder's dy
};

/// What one transition measured, before the update.
struct IcmLosses {
  double forward = 0.0;  ///< (1 / features) sum (forward(phi_prev, a) - phi)^2: the icm signal's interest
  double inverse = 0.0;  ///< -log softmax(inverse(phi_prev, phi))[a]
  int predicted = 0;     ///< the inverse model's most likely level (the lowest on ties)
};

/// The three networks drawn from `init` (the signal's own stream): the encoder, the inverse model, then the
/// forward model, each by make_mlp with output gain 1.
IcmNet make_icm(const IcmParams& params, core::Rng& init);

/// phi(x) with the encoder as it is, written to `phi` (features values). Changes no weight.
void icm_encode(IcmNet& net, std::span<const float> x, std::span<float> phi);

/// One transition S_(t-1) --level--> S_t: fills phi_prev and phi with the current encoder, measures both
/// losses, then (when `train`) takes one SGD step of every network on (1 - beta) L_inverse (encoder and
/// inverse model) and beta L_forward (forward model only). `level` is in 0..actions - 1.
IcmLosses icm_observe(IcmNet& net, std::span<const float> s_prev, int level, std::span<const float> s,
                      bool train = true);

/// Appends the sizes and the three networks' weights (activations, gradients and scratch are not saved).
void save_icm(const IcmNet& net, core::ByteWriter& out);

/// Reads what save_icm wrote into `net`, made with the same params: "" or what is wrong (`net` then
/// unchanged).
std::string restore_icm(IcmNet& net, core::ByteReader& in);

}  // namespace autotelic::learn
