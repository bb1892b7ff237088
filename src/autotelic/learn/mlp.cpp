#include "autotelic/learn/mlp.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

#include "autotelic/core/check.hpp"
#include "autotelic/learn/kernels.hpp"
#include "autotelic/learn/srn.hpp"

namespace autotelic::learn {
namespace {

std::size_t n(int a) { return static_cast<std::size_t>(a); }

// tanh(x) = 2 sigmoid(2x) - 1 on the SRN's own sigmoid, so that the bits do not depend on libm's tanh
// (saturating at |x| = 7.5, where it is within 1e-6 of +-1).
float tanh_of(float x) { return 2.0f * sigmoid(2.0f * x) - 1.0f; }

// A rows x cols matrix ([from][to]) with orthonormal rows or columns, whichever are fewer, times gain.
std::vector<float> orthogonal(int rows, int cols, double gain, core::Rng& init) {
  const int k = rows < cols ? rows : cols, len = rows < cols ? cols : rows;
  std::vector<double> v(n(k) * n(len));
  for (double& x : v) x = init.normal();
  for (int a = 0; a < k; ++a) {  // modified Gram-Schmidt
    double* va = &v[n(a) * n(len)];
    for (int b = 0; b < a; ++b) {
      const double* vb = &v[n(b) * n(len)];
      double dot = 0.0;
      for (int i = 0; i < len; ++i) dot += va[i] * vb[i];
      for (int i = 0; i < len; ++i) va[i] -= dot * vb[i];
    }
    double norm = 0.0;
    for (int i = 0; i < len; ++i) norm += va[i] * va[i];
    norm = std::sqrt(norm);
    for (int i = 0; i < len; ++i) va[i] /= norm;
  }
  std::vector<float> w(n(rows) * n(cols));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = rows < cols ? v[n(r) * n(len) + n(c)] : v[n(c) * n(len) + n(r)];
      w[n(r) * n(cols) + n(c)] = static_cast<float>(gain * x);
    }
  }
  return w;
}

// out[j] = tanh(b[j] + sum over i, increasing, of x[i] w[i][j]); zero inputs skipped.
void dense_tanh(std::span<const float> x, const std::vector<float>& w, const std::vector<float>& b,
                std::vector<float>& out) {
  const std::size_t m = out.size();
  std::copy(b.begin(), b.end(), out.begin());
  for_each_nonzero(x, [&](std::size_t i, float v) {
    const float* row = &w[i * m];
    for (std::size_t j = 0; j < m; ++j) out[j] += v * row[j];
  });
  for (float& o : out) o = tanh_of(o);
}

// grad_w[i][j] += x[i] d[j] (zero inputs skipped), grad_b[j] += d[j].
void add_outer(std::span<const float> x, std::span<const float> d, std::vector<float>& gw,
               std::vector<float>& gb) {
  const std::size_t m = d.size();
  for_each_nonzero(x, [&](std::size_t i, float v) {
    float* row = &gw[i * m];
    for (std::size_t j = 0; j < m; ++j) row[j] += v * d[j];
  });
  for (std::size_t j = 0; j < m; ++j) gb[j] += d[j];
}

// back[i] = (sum over j, increasing, of w[i][j] d[j]) (1 - a[i]^2): a tanh layer's delta.
void tanh_delta(const std::vector<float>& w, std::span<const float> d, const std::vector<float>& a,
                std::vector<float>& back) {
  const std::size_t m = d.size();
  for (std::size_t i = 0; i < back.size(); ++i) {
    const float* row = &w[i * m];
    float s = 0.0f;
    for (std::size_t j = 0; j < m; ++j) s += row[j] * d[j];
    back[i] = s * (1.0f - a[i] * a[i]);
  }
}

}  // namespace

MlpTensors zero_tensors_like(const Mlp& net) {
  MlpTensors g;
  g.w1.assign(n(net.in) * n(net.hidden), 0.0f);
  g.b1.assign(n(net.hidden), 0.0f);
  g.w2.assign(n(net.hidden) * n(net.hidden), 0.0f);
  g.b2.assign(n(net.hidden), 0.0f);
  g.w3.assign(n(net.hidden) * n(net.out), 0.0f);
  g.b3.assign(n(net.out), 0.0f);
  return g;
}

Mlp make_mlp(int in, int hidden, int out, double out_gain, core::Rng& init) {
  AUTOTELIC_ASSERT(in >= 1 && hidden >= 1 && out >= 1);
  Mlp net;
  net.in = in;
  net.hidden = hidden;
  net.out = out;
  net.w = zero_tensors_like(net);
  const double gain = std::sqrt(2.0);
  net.w.w1 = orthogonal(in, hidden, gain, init);
  net.w.w2 = orthogonal(hidden, hidden, gain, init);
  net.w.w3 = orthogonal(hidden, out, out_gain, init);
  net.h1.assign(n(hidden), 0.0f);
  net.h2.assign(n(hidden), 0.0f);
  net.y.assign(n(out), 0.0f);
  net.d1.assign(n(hidden), 0.0f);
  net.d2.assign(n(hidden), 0.0f);
  return net;
}

void mlp_forward(Mlp& net, std::span<const float> x) {
  AUTOTELIC_ASSERT(static_cast<int>(x.size()) == net.in);
  dense_tanh(x, net.w.w1, net.w.b1, net.h1);
  dense_tanh(net.h1, net.w.w2, net.w.b2, net.h2);
  const std::size_t m = net.y.size();
  std::copy(net.w.b3.begin(), net.w.b3.end(), net.y.begin());
  for (std::size_t i = 0; i < net.h2.size(); ++i) {
    const float* row = &net.w.w3[i * m];
    for (std::size_t j = 0; j < m; ++j) net.y[j] += net.h2[i] * row[j];
  }
}

void mlp_backward(Mlp& net, std::span<const float> x, std::span<const float> dy, MlpTensors& grad) {
  AUTOTELIC_ASSERT(static_cast<int>(dy.size()) == net.out && static_cast<int>(x.size()) == net.in);
  // Every delta comes from the weights as they are; the gradients are added after.
  tanh_delta(net.w.w3, dy, net.h2, net.d2);
  tanh_delta(net.w.w2, net.d2, net.h1, net.d1);
  {
    const std::size_t m = dy.size();  // the output layer: h2 is dense, no skip
    for (std::size_t i = 0; i < net.h2.size(); ++i) {
      float* row = &grad.w3[i * m];
      for (std::size_t j = 0; j < m; ++j) row[j] += net.h2[i] * dy[j];
    }
    for (std::size_t j = 0; j < m; ++j) grad.b3[j] += dy[j];
  }
  add_outer(net.h1, net.d2, grad.w2, grad.b2);
  add_outer(x, net.d1, grad.w1, grad.b1);
}

void mlp_input_gradient(const Mlp& net, std::span<float> dx) {
  AUTOTELIC_ASSERT(static_cast<int>(dx.size()) == net.in);
  const std::size_t m = net.d1.size();
  for (std::size_t i = 0; i < dx.size(); ++i) {
    const float* row = &net.w.w1[i * m];
    float s = 0.0f;
    for (std::size_t j = 0; j < m; ++j) s += row[j] * net.d1[j];
    dx[i] = s;
  }
}

void mlp_sgd_step(Mlp& net, MlpTensors& grad, float rate, std::span<const float> x,
                  std::span<const float> x_other) {
  // w1 row by row: the row of an input that was 0 in every pass has a zero gradient (add_outer skips it), and
  // w - rate * 0 is w, so such a row is left alone. With the passes' inputs given, the rows are found from
  // them; else from the gradient's bits. The camera image is mostly background.
  AUTOTELIC_ASSERT(x.empty() || static_cast<int>(x.size()) == net.in);
  AUTOTELIC_ASSERT(x_other.empty() || static_cast<int>(x_other.size()) == net.in);
  const std::size_t m = n(net.hidden);
  for (std::size_t i = 0; i < n(net.in); ++i) {
    float* g = &grad.w1[i * m];
    if (!x.empty()) {
      if (x[i] == 0.0f && (x_other.empty() || x_other[i] == 0.0f)) continue;
    } else {
      std::uint32_t bits = 0;  // any bit set: a value other than +0
      for (std::size_t j = 0; j < m; ++j) {
        std::uint32_t b;
        std::memcpy(&b, &g[j], sizeof b);
        bits |= b;
      }
      if (bits == 0) continue;
    }
    float* w = &net.w.w1[i * m];
    for (std::size_t j = 0; j < m; ++j) {
      w[j] -= rate * g[j];
      g[j] = 0.0f;
    }
  }
  std::vector<float>* ws[] = {&net.w.b1, &net.w.w2, &net.w.b2, &net.w.w3, &net.w.b3};
  std::vector<float>* gs[] = {&grad.b1, &grad.w2, &grad.b2, &grad.w3, &grad.b3};
  for (int k = 0; k < 5; ++k) {
    std::vector<float>& w = *ws[k];
    std::vector<float>& g = *gs[k];
    AUTOTELIC_ASSERT(w.size() == g.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
      w[i] -= rate * g[i];
      g[i] = 0.0f;
    }
  }
}

void save_mlp(const Mlp& net, core::ByteWriter& out) {
  out.put<std::int32_t>(net.in);
  out.put<std::int32_t>(net.hidden);
  out.put<std::int32_t>(net.out);
  net.w.for_each([&](const std::vector<float>& t) { out.put_floats(t); });
}

std::string restore_mlp(Mlp& net, core::ByteReader& in) {
  std::int32_t sizes[3] = {};
  for (std::int32_t& v : sizes) {
    if (!in.get(v)) return "truncated mlp sizes";
  }
  if (sizes[0] != net.in || sizes[1] != net.hidden || sizes[2] != net.out) return "mlp of other sizes";
  MlpTensors w = zero_tensors_like(net);
  bool ok = true;
  w.for_each([&](std::vector<float>& t) { ok = ok && in.get_floats(t); });
  if (!ok) return "truncated mlp weights";
  if (*first_non_finite(w)) return "non-finite mlp weights";
  net.w = std::move(w);
  return "";
}

const char* first_non_finite(const MlpTensors& t) {
  const char* names[] = {"w1", "b1", "w2", "b2", "w3", "b3"};
  const std::vector<float>* tensors[] = {&t.w1, &t.b1, &t.w2, &t.b2, &t.w3, &t.b3};
  for (int k = 0; k < 6; ++k) {
    for (float v : *tensors[k]) {
      if (!std::isfinite(v)) return names[k];
    }
  }
  return "";
}

}  // namespace autotelic::learn
