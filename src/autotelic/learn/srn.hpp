#pragma once
// The paper's simple recurrent network (Figure 1) with conx 6.13 bank semantics (docs/model.md, Network).
//
// Banks: inputs Min(1), S(400), C(30); hidden H(30); outputs Mout(8), P(400). A mobile robot (docs/beyond.md,
// Drives) has Min(2) (turn level / 8, drive level / 8) and Mout(16) (the turn group's 8 bits, then the drive
// group's). Every bank is fully
// connected to H; H, Mout and P have biases. Two passes use two subsets of the banks:
//   motor pass      (steps 5 and 7): S, C -> H -> Mout   (Min and P disabled)
//   prediction pass (steps 6 and 8): Min, S, C -> H -> P (Mout disabled)
// A weight changes only when both of its layers are active, so S->H, C->H and the hidden bias are
// shared by both tasks, Min->H and H->P belong to prediction, H->Mout to control.
//
// Everything is float32 and sized in make_srn; no pass allocates.
//
// Fixed arithmetic, so that every build and ISA gives the same bits (compiled with -ffp-contract=off,
// never -ffast-math):
//   hidden net  = ((b_h + sum over S rows i, increasing) + sum over C rows i, increasing)
//                 [+ sum over Min units i, increasing, of Min_i * w_min_h[i]]
//   output net  = b + sum over hidden units j, increasing, of w[j][k] * h[j]
//   hidden back = sum_k w[j][k] * delta[k] in 16 partial sums (lane l takes the k with k % 16 == l, in
//                 increasing k), then lane l += lane l + 8, l += l + 4, l += l + 2, and lane 0 + lane 1
//   dW          = delta_to * (eta * a_from) [+ momentum * dW_prev]; biases have a_from = 1
//   sigmoid     uses its own exp (Cody-Waite reduction and Cephes' polynomial, about 1 ulp), not libm's
// Zero S inputs are skipped in the S->H sums (adding 0 * w changes nothing) and, with momentum 0, in
// the S->H update (their dW is exactly 0).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bank.hpp"
#include "autotelic/core/keys.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {

/// The network's sizes and training constants. Defaults from docs/model.md.
struct SrnParams {
  int motor_in = 1;   ///< Min: the motor action, one unit in [0, 1] per motor group; 1 or 2 (a mobile robot)
  int state = 400;    ///< S: the 40 x 10 camera image
  int context = 30;   ///< C: copy of a previous hidden pattern
  int hidden = 30;    ///< H
  int motor_out = 8;  ///< Mout: one unit per motor bit (16 for a mobile robot: turn, then drive)
  int prediction = 400;  ///< P: the predicted next image
  /// V: the actor-critic's linear value unit on the motor pass's hidden layer (1), or none (0)
  int value = 0;
  float init_range = 0.1f;  ///< weights and biases start uniform in [-init_range, init_range]
  float momentum = 0.0f;    ///< dW = eta * delta * a + momentum * dW_prev (conx's default is 0.9)
  float flat_spot = 0.1f;   ///< conx's sigmoid-prime offset: delta = error * (a(1 - a) + flat_spot)
};

/// The network's config keys (`network.*`); its bank sizes follow from the camera and the senses.
template <class V>
void visit_keys(SrnParams& n, core::Keys<V>& v) {
  v.key("network.hidden", n.hidden, "hidden units (the context bank has as many)", core::closed(1, 4096));
  v.key("network.init_range", n.init_range, "weights and biases start uniform in [-init_range, init_range]",
        core::closed(0, 10));
  v.key("network.momentum", n.momentum, "momentum of every weight update (conx's default is 0.9)",
        core::open_high(0, 1));
  v.key("network.flat_spot", n.flat_spot, "conx's sigmoid-prime offset added to a(1 - a)",
        core::closed(0, 1));
}

/// A tensor of a learner's own network beside the SRN (PPO's mlp policy), as a network file keeps it.
struct NamedTensor {
  std::string name;
  std::vector<float> values;
};

/// One set of tensors of the network's shape: the weights, or their last changes (momentum).
/// Input-to-hidden matrices are stored [input][hidden], hidden-to-output ones [hidden][output].
struct SrnTensors {
  std::vector<float> w_min_h;   ///< motor_in x hidden
  std::vector<float> w_s_h;     ///< state x hidden
  std::vector<float> w_c_h;     ///< context x hidden
  std::vector<float> b_h;       ///< hidden
  std::vector<float> w_h_mout;  ///< hidden x motor_out
  std::vector<float> b_mout;    ///< motor_out
  std::vector<float> w_h_p;     ///< hidden x prediction
  std::vector<float> b_p;       ///< prediction
  std::vector<float> w_h_v;     ///< hidden x value: the critic's weights (empty without a value unit)
  std::vector<float> b_v;       ///< value
};

/// The network with its weights, momentum terms, the activations of its last passes and scratch space.
/// Fields are public for inspection, saving and tests; change them only through the functions below.
struct Srn {
  SrnParams params;
  /// The banks of S and P it was made for (docs/how-to/senses.md), recorded in network.bin; empty: the camera
  /// alone (the paper's).
  core::BankLayout banks;
  SrnTensors w;   ///< weights and biases
  SrnTensors dw;  ///< previous weight change, for momentum. Kept only when momentum != 0; with
                  ///< momentum 0 it is never read and stays 0 (writing it would double the memory traffic)

  /// Tensors of the learner's own networks beside it, as read from a network file (PPO's mlp policy); empty
  /// for every other learner and in a live learner (which keeps them itself). The passes never read them.
  std::vector<NamedTensor> extra;

  /// Bumped by every weight update; a pass's cached activations are valid while it is unchanged.
  std::uint64_t weight_version = 0;

  // Activations of the last motor pass.
  std::vector<float> motor_hidden;                  ///< H of the motor pass
  std::vector<float> motor_out;                     ///< Mout activations in (0, 1)
  std::uint64_t motor_version = ~std::uint64_t{0};  ///< weight_version the motor pass saw

  // Activations of the last prediction pass.
  std::vector<float> pred_hidden;  ///< H of the prediction pass (the paper's C_t after step 6)
  std::vector<float> prediction;   ///< P activations in (0, 1)
  std::uint64_t pred_version = ~std::uint64_t{0};  ///< weight_version the prediction pass saw

  // Scratch, sized once.
  std::vector<float> hidden_net;    ///< net input of H from S, C and bias of the last motor pass; its
                                    ///< prediction pass adds Min (predict_forward_after_motor)
  std::vector<float> delta_out;     ///< output deltas (max of motor_out, prediction)
  std::vector<float> delta_hidden;  ///< hidden deltas
};

/// A network of the given shape, weights drawn from `init` (the run's network-init stream), one
/// float(init.uniform(-init_range, init_range)) per value: the tensors in SrnTensors order (w_min_h,
/// w_s_h, w_c_h, b_h, w_h_mout, b_mout, w_h_p, b_p), each in storage order. dw and activations start at 0.
/// A value unit (params.value = 1) starts at 0 and draws nothing, so the other weights are the same bits
/// with or without it.
Srn make_srn(const SrnParams& params, core::Rng& init);

/// conx's activation: 1 / (1 + exp(-clip(net, -15, 15))), with the network's own exp (within a few
/// float ulps of the exact value, the same bits everywhere). The passes use exactly this function.
float sigmoid(float net);

/// Motor pass forward (step 7; step 5 reuses it): S, C -> H -> Mout. Fills motor_hidden, motor_out.
void motor_forward(Srn& net, std::span<const float> s, std::span<const float> c);

/// The most Min units a network can have (a mobile robot's turn and drive).
inline constexpr int kMaxMotorIn = 2;

/// Every C unit's value at a leg's start [paper] (docs/model.md, first steps of a leg).
inline constexpr float kContextReset = 0.5f;

/// Prediction pass forward (step 8; step 6 reuses it): Min, S, C -> H -> P, `min` of motor_in values.
/// Fills pred_hidden, prediction; leaves hidden_net (the motor pass's) alone.
void predict_forward(Srn& net, std::span<const float> min, std::span<const float> s,
                     std::span<const float> c);

/// The same for the paper's single Min unit.
inline void predict_forward(Srn& net, float min, std::span<const float> s, std::span<const float> c) {
  predict_forward(net, std::span<const float>(&min, 1), s, c);
}

/// Step 8 right after step 7: the prediction pass on the S and C of the last motor_forward, reusing its
/// hidden net (only Min is added). Same bits as predict_forward(net, min, s, c). The weights must not
/// have changed since that motor_forward (motor_version == weight_version, asserted in debug builds).
void predict_forward_after_motor(Srn& net, std::span<const float> min);

/// The same for the paper's single Min unit.
inline void predict_forward_after_motor(Srn& net, float min) {
  predict_forward_after_motor(net, std::span<const float>(&min, 1));
}

/// Step 5: one backpropagation pass of the motor pass toward `target` (8 values) with rate `eta`.
/// If the cached motor pass was made on the same weights (motor_version == weight_version) the caller
/// promises it was on the same s and c, and its activations are reused; otherwise it runs forward first.
/// Changes S->H, C->H, b_h, H->Mout, b_mout only.
void motor_backprop(Srn& net, std::span<const float> s, std::span<const float> c,
                    std::span<const float> target, float eta);

/// Step 6: one backpropagation pass of the prediction pass toward `target` (400 values), same cache rule;
/// `min` holds motor_in values. Changes Min->H, S->H, C->H, b_h, H->P, b_p only. pred_hidden keeps the
/// hidden pattern of its forward pass (the paper's C_t).
void predict_backprop(Srn& net, std::span<const float> min, std::span<const float> s,
                      std::span<const float> c, std::span<const float> target, float eta);

/// The same for the paper's single Min unit.
inline void predict_backprop(Srn& net, float min, std::span<const float> s, std::span<const float> c,
                             std::span<const float> target, float eta) {
  predict_backprop(net, std::span<const float>(&min, 1), s, c, target, eta);
}

/// Half the summed squared error 0.5 * sum (target - a)^2 of a pass's outputs: the loss whose gradient
/// backprop follows when flat_spot is 0 (used by the gradient check).
double half_squared_error(std::span<const float> outputs, std::span<const float> target);

}  // namespace autotelic::learn
