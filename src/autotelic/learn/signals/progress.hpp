#pragma once
// Learning progress over a sliding history of errors (Oudeyer, Kaplan & Hafner 2007; docs/how-to/signals.md):
// with the last (theta + window) errors newest first, progress = mean(e[window .. window + theta)) -
// mean(e[0 .. theta)), the fall of the error from an older stretch to the newest. Shared by
// progress-centroid (a history per pixel) and learning-progress (a history per region).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/check.hpp"

namespace autotelic::learn {

/// The two lengths of a progress history. Defaults: the IAC defaults of Pyro's implementation.
struct ProgressWindow {
  int window = 10;  ///< how far back the older stretch starts
  int theta = 20;   ///< how many errors each stretch averages
  int length() const { return window + theta; }
};

/// The kernels of a push (progress.cpp, with SIMD copies that give the same bits): sum_new[i] += e[i] -
/// leaving_new[i], sum_old[i] += entering_old[i] - leaving_old[i] (in double), dst[i] = e[i]; `leaving_old`
/// may be `dst` (read before written).
void progress_push(const float* e, const float* leaving_new, const float* entering_old,
                   const float* leaving_old, float* dst, double* sum_new, double* sum_old, int n);
/// out[i] = float((sum_old[i] - sum_new[i]) * inv_theta).
void progress_map(const double* sum_old, const double* sum_new, float* out, int n, double inv_theta);

/// `count` histories that are all given an error at once (one per pixel), stored slot-major so that one
/// push touches each history's two running sums. Sums are doubles of floats, kept (and checkpointed)
/// rather than recomputed, so a push costs four additions per history whatever the window.
class ProgressHistories {
 public:
  ProgressHistories() = default;
  ProgressHistories(ProgressWindow w, int count)
      : w_(w),
        count_(count),
        ring_(static_cast<std::size_t>(w.length()) * count, 0.0f),
        sum_new_(count, 0.0),
        sum_old_(count, 0.0),
        zeros_(count, 0.0f) {
    AUTOTELIC_ASSERT(w.window >= 1 && w.theta >= 1 && count >= 1);
  }

  /// Files error e[i] into history i, for every i (e.size() == count). Never allocates.
  void push(std::span<const float> e) {
    AUTOTELIC_ASSERT(e.size() == static_cast<std::size_t>(count_));
    const int len = w_.length();
    // Newest first, e_old[k] is slot (head - k) mod len; the slot len - 1 back is the one overwritten. An
    // error not yet filed counts as 0 (the zero slot).
    const float* leaving_new =
        filled_ >= w_.theta ? slot(w_.theta - 1) : zeros();  // leaves the newest stretch
    const float* entering_old = filled_ >= w_.window ? slot(w_.window - 1) : zeros();  // enters the older
    const int next = filled_ == 0 ? 0 : (head_ + 1) % len;
    float* dst = ring_.data() + static_cast<std::size_t>(next) * count_;
    if (filled_ >= len) {
      // e_old[len - 1] leaves the older stretch: it is the slot this push overwrites, read first.
      push_slots(e.data(), leaving_new, entering_old, dst, dst);
    } else {
      push_slots(e.data(), leaving_new, entering_old, zeros(), dst);
    }
    head_ = next;
    if (filled_ < len) ++filled_;
  }

  /// push(e), then out[i] = float(progress(i)) (0 before full()).
  void push(std::span<const float> e, std::span<float> out) {
    AUTOTELIC_ASSERT(out.size() == static_cast<std::size_t>(count_));
    push(e);
    if (!full()) {
      std::fill(out.begin(), out.end(), 0.0f);
      return;
    }
    progress_map(sum_old_.data(), sum_new_.data(), out.data(), count_, 1.0 / w_.theta);
  }

  /// All histories hold window + theta errors: progress means something.
  bool full() const { return filled_ >= w_.length(); }
  /// History i's progress: mean of the older stretch minus mean of the newest (0 before full()).
  double progress(int i) const { return full() ? (sum_old_[i] - sum_new_[i]) * (1.0 / w_.theta) : 0.0; }
  int count() const { return count_; }
  int filled() const { return filled_; }

  void save(core::ByteWriter& out) const {
    out.put<std::int32_t>(head_);
    out.put<std::int32_t>(filled_);
    for (float v : ring_) out.put(v);
    for (double v : sum_new_) out.put(v);
    for (double v : sum_old_) out.put(v);
  }
  std::string restore(core::ByteReader& in) {
    std::int32_t head = 0, filled = 0;
    if (!in.get(head) || !in.get(filled)) return "truncated progress history";
    if (head < 0 || head >= w_.length() || filled < 0 || filled > w_.length()) return "bad progress history";
    for (float& v : ring_) {
      if (!in.get(v)) return "truncated progress history";
    }
    for (std::vector<double>* sums : {&sum_new_, &sum_old_}) {
      for (double& v : *sums) {
        if (!in.get(v) || !std::isfinite(v)) return "truncated or bad progress sums";
      }
    }
    head_ = head;
    filled_ = filled;
    return "";
  }

 private:
  // The four running-sum updates of one push over every history; `leaving_old` may be `dst`.
  void push_slots(const float* e, const float* leaving_new, const float* entering_old,
                  const float* leaving_old, float* dst) {
    progress_push(e, leaving_new, entering_old, leaving_old, dst, sum_new_.data(), sum_old_.data(), count_);
  }
  const float* zeros() const { return zeros_.data(); }

  // The slot of e_old[k] (k back from the newest) before a push; only read for k < filled_.
  const float* slot(int k) const {
    const int len = w_.length();
    return ring_.data() + static_cast<std::size_t>(((head_ - k) % len + len) % len) * count_;
  }

  ProgressWindow w_;
  int count_ = 0;
  int head_ = 0;    ///< the newest slot
  int filled_ = 0;  ///< errors held per history, up to length()
  std::vector<float> ring_;
  std::vector<double> sum_new_, sum_old_;
  std::vector<float> zeros_;  ///< stands for errors not yet filed
};

}  // namespace autotelic::learn
