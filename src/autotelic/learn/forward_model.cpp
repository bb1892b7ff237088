#include "autotelic/learn/forward_model.hpp"

#include <algorithm>

#include "autotelic/core/check.hpp"

namespace autotelic::learn {

std::span<const float> in_prediction_layout(const core::BankLayout& layout, std::span<const float> s,
                                            std::span<float> gathered) {
  if (gathered.empty()) return s;
  AUTOTELIC_ASSERT(gathered.size() == static_cast<std::size_t>(layout.p_size));
  core::gather_predicted(layout, s, gathered);
  return gathered;
}

void prediction_error_map(std::span<const float> s, std::span<const float> p, std::span<float> error) {
  AUTOTELIC_ASSERT(s.size() == p.size() && error.size() == p.size());
  for (std::size_t i = 0; i < p.size(); ++i) error[i] = s[i] - p[i];
}

void train_prediction(Srn& net, std::span<const float> min, std::span<const float> s_prev,
                      std::span<const float> c_prev, std::span<const float> target, float eta,
                      std::span<float> c_next) {
  AUTOTELIC_ASSERT(c_next.size() == net.pred_hidden.size());
  predict_backprop(net, min, s_prev, c_prev, target, eta);
  std::copy(net.pred_hidden.begin(), net.pred_hidden.end(), c_next.begin());
}

}  // namespace autotelic::learn
