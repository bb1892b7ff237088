#pragma once
// Random network distillation (Burda et al. 2018; docs/how-to/signals.md, `rnd`): a fixed random target
// network f and a trained predictor g of the same shape, inputs -> hidden sigmoid units -> linear outputs,
// on the normalised camera image x = clip((S_t - mean) / sigma, -clip, clip) with per-pixel running
// statistics. interest = mean over the outputs of (g(x) - f(x))^2; g follows plain SGD toward f(x).
// This is the network only; the `rnd` signal (learn/signals/) wraps it.
//
// Loss and update: L = (1/K) sum_k (g_k - f_k)^2 over the K outputs, exactly the interest, and every
// predictor weight takes w <- w - rate * dL/dw (no momentum). Backprop computes, all in float:
//   delta_out[k]    = (2/K) * (g_k - f_k)                                   (= dL/dg_k)
//   delta_hidden[j] = (sum over k, increasing, of w_ho[j][k] * delta_out[k]) * h_j (1 - h_j)
//                     with the output weights as they were before this step
//   w <- w + delta_to * (-rate * a_from); biases have a_from = 1.
// h_j (1 - h_j) is the derivative of the unclipped logistic; learn::sigmoid clips its net input at +-15,
// where the two differ by less than 3.1e-7.
//
// Fixed arithmetic, so that every build gives the same bits (-ffp-contract=off, no -ffast-math):
//   every layer's net = b[j] + ((a_0[j] + a_1[j]) + (a_2[j] + a_3[j])), a_l[j] the sum over the inputs i
//                with i % 4 == l, increasing, of in[i] * w[i][j] (four chains hide the additions' latency)
//   interest   = (sum over k, increasing, in double, of (g_k - f_k)^2) / K
//   normaliser: Welford's update in double per pixel, with 1 / count taken once; sigma = sqrtf of the
//               variance rounded to float, x = float(s - mean) / sigma in float, then clipped.
//
// Every buffer is sized in make_rnd; no per-step function allocates.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"

namespace autotelic::learn {

/// The networks' sizes and training constants. Defaults from docs/beyond.md (Signals, `rnd`).
struct RndParams {
  int inputs = 400;    ///< the 40 x 10 camera image
  int hidden = 32;     ///< sigmoid hidden units of each network
  int outputs = 16;    ///< linear outputs of each network
  float rate = 0.01f;  ///< predictor SGD step: w <- w - rate * dL/dw
  double clip = 5.0;   ///< normalised inputs are clipped to [-clip, clip] (in standard deviations)
};

/// The weights of one network. w_xh is stored [input][hidden], w_ho [hidden][output].
struct RndLayers {
  std::vector<float> w_xh;  ///< inputs x hidden
  std::vector<float> b_h;   ///< hidden
  std::vector<float> w_ho;  ///< hidden x outputs
  std::vector<float> b_o;   ///< outputs
};

/// The target, the predictor, the input normaliser and the activations of the last forward pass.
/// Fields are public for inspection, saving and tests; change them only through the functions below.
struct RndNet {
  RndParams params;
  RndLayers target;     ///< f: fixed after make_rnd
  RndLayers predictor;  ///< g: trained by rnd_train

  // The normaliser: per-pixel running mean and sum of squared deviations (Welford), in double.
  std::uint64_t count = 0;   ///< images observed
  std::vector<double> mean;  ///< inputs: running mean of each pixel
  std::vector<double> m2;    ///< inputs: running sum of (s - mean)^2 of each pixel

  // The last normalised input and forward pass.
  std::vector<float> x;              ///< inputs: the normalised image both networks see
  std::vector<float> target_hidden;  ///< hidden: f's hidden activations in (0, 1)
  std::vector<float> target_out;     ///< outputs: f(x)
  std::vector<float> pred_hidden;    ///< hidden: g's hidden activations in (0, 1)
  std::vector<float> pred_out;       ///< outputs: g(x)

  // Scratch of rnd_train, sized once.
  std::vector<float> delta_out;     ///< outputs: dL/dg_k
  std::vector<float> delta_hidden;  ///< hidden: dL/d(hidden net input)
};

/// Both networks of the given shape, drawn from `init` (the signal's own stream): the target first, then
/// the predictor, each in RndLayers order (w_xh, b_h, w_ho, b_o) and each tensor in storage order, one
/// float(init.uniform(-a, a)) per value with a = 1 / sqrt(fan_in) of the layer (inputs for w_xh and b_h,
/// hidden for w_ho and b_o; the bound of PyTorch's nn.Linear default init; Burda et al. used orthogonal
/// init, which would need a QR decomposition). The normaliser starts empty (count 0), activations at 0.
RndNet make_rnd(const RndParams& params, core::Rng& init);

/// Adds the image `s` (inputs values) to the per-pixel running mean and variance (Welford).
void rnd_observe(RndNet& net, std::span<const float> s);

/// net.x = clip((s - mean) / sigma, -clip, clip) per pixel, sigma = sqrt(var + 1e-8) with the population
/// variance var = m2 / count. With count 0 (no statistics yet), x = 0.
void rnd_normalise(RndNet& net, std::span<const float> s);

/// Both networks on net.x: fills the hidden and output activations and returns the interest,
/// mean over the outputs of (g(x) - f(x))^2 (= the loss L).
double rnd_forward(RndNet& net);

/// One SGD step of the predictor on L of the last rnd_forward (its x and activations; the caller must
/// not change them in between): w <- w - rate * dL/dw. The target is never changed.
void rnd_train(RndNet& net);

/// Appends the whole state: the sizes, both networks' weights, the normaliser (count, mean, m2).
/// Activations and scratch are not saved (the next step recomputes them).
void save_rnd(const RndNet& net, core::ByteWriter& out);

/// Reads what save_rnd wrote into `net`, made with the same params: "" on success, else a message (and
/// `net` is left unchanged) for truncated bytes, sizes other than net's, or non-finite values.
std::string restore_rnd(RndNet& net, core::ByteReader& in);

}  // namespace autotelic::learn
