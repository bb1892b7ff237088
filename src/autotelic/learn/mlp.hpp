#pragma once
// The field's small policy networks (docs/how-to/learners.md, PPO's `ppo.policy = "mlp"`): two tanh layers
// of `hidden` units and a linear output, as CleanRL's ppo.py builds its actor and its critic, with
// orthogonal initial weights [Saxe et al. 2014] of gain sqrt(2) for the hidden layers and a chosen gain for
// the output, biases 0.
//
// Float32, weights stored [from][to], sized in make_mlp; no pass allocates. Fixed loop orders (the same bits
// on every build, as srn.hpp; tanh is 2 sigmoid(2x) - 1 on the SRN's sigmoid): a unit's net input is its bias plus the inputs' terms in increasing input
// order; zero inputs are skipped (adding 0 * w changes nothing), as the camera image is mostly background.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {

/// One set of tensors of an MLP's shape: its parameters, or gradients with respect to them.
struct MlpTensors {
  std::vector<float> w1, b1;  ///< in x hidden, hidden
  std::vector<float> w2, b2;  ///< hidden x hidden, hidden
  std::vector<float> w3, b3;  ///< hidden x out, out

  /// Every tensor, in the order above (for saving, optimisers and gradient norms).
  template <class F>
  void for_each(F&& f) {
    for (std::vector<float>* t : {&w1, &b1, &w2, &b2, &w3, &b3}) f(*t);
  }
  template <class F>
  void for_each(F&& f) const {
    for (const std::vector<float>* t : {&w1, &b1, &w2, &b2, &w3, &b3}) f(*t);
  }
};

/// An MLP in -> tanh(hidden) -> tanh(hidden) -> out, with the activations of its last forward pass.
struct Mlp {
  int in = 0, hidden = 0, out = 0;
  MlpTensors w;
  std::vector<float> h1, h2, y;  ///< the last forward pass: both hidden layers and the outputs
  std::vector<float> d1, d2;     ///< backward scratch: the hidden layers' deltas
};

/// Zero tensors of `net`'s shape (a gradient accumulator).
MlpTensors zero_tensors_like(const Mlp& net);

/// An MLP with orthogonal weights from `init`: gain sqrt(2) for both hidden layers and `out_gain` for the
/// output (CleanRL: 0.01 for an actor's logits, 1 for a critic's value); biases 0. Each weight matrix draws
/// min(rows, cols) standard normal vectors of length max(rows, cols) (init.normal(), in order), made
/// orthonormal by modified Gram-Schmidt in double.
Mlp make_mlp(int in, int hidden, int out, double out_gain, core::Rng& init);

/// The forward pass on x (`in` values): fills h1, h2 and y.
void mlp_forward(Mlp& net, std::span<const float> x);

/// Adds to `grad` the gradient of a loss whose gradient at the outputs is `dy`, through the last forward
/// pass, which must have been on `x`. Changes no weight.
void mlp_backward(Mlp& net, std::span<const float> x, std::span<const float> dy, MlpTensors& grad);

/// dL/dx of the last mlp_backward (the loss's gradient at the inputs, `in` values), from its deltas and the
/// weights as they are: dx[i] = sum over j, increasing, of w1[i][j] d1[j]. For a network that feeds on
/// another's outputs (the curiosity signals' models on a trained encoder).
void mlp_input_gradient(const Mlp& net, std::span<float> dx);

/// Plain SGD: every weight w <- w - rate * g (the tensors in for_each order), then `grad` is zeroed. A row of
/// w1 whose input was 0 in every backward pass since the last step has no gradient and is skipped (that
/// changes nothing). `x` and `x_other`, when given, are those passes' inputs (every pass was on one of them):
/// the rows to skip are then read from them instead of from the gradient.
void mlp_sgd_step(Mlp& net, MlpTensors& grad, float rate, std::span<const float> x = {},
                  std::span<const float> x_other = {});

/// Appends the sizes (in, hidden, out as int32) and every weight tensor in for_each order.
void save_mlp(const Mlp& net, core::ByteWriter& out);

/// Reads what save_mlp wrote into `net`, made with the same sizes: "" on success, else what is wrong
/// (truncated bytes, other sizes, a non-finite weight), and `net` is left unchanged.
std::string restore_mlp(Mlp& net, core::ByteReader& in);

/// The name of the first tensor holding a NaN or an infinity, or "".
const char* first_non_finite(const MlpTensors& t);

}  // namespace autotelic::learn
