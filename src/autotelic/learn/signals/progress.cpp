#include "autotelic/learn/signals/progress.hpp"

// As in srn.cpp: on x86-64 GCC also builds AVX2 and AVX-512 copies of the two loops, chosen at load time;
// element-wise arithmetic in a fixed order (and -ffp-contract=off) gives every copy the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(AUTOTELIC_NO_SIMD_CLONES)
#define AUTOTELIC_PROGRESS_KERNEL \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), noinline))
#else
#define AUTOTELIC_PROGRESS_KERNEL
#endif

namespace autotelic::learn {

AUTOTELIC_PROGRESS_KERNEL void progress_push(const float* __restrict e, const float* __restrict leaving_new,
                                             const float* __restrict entering_old, const float* leaving_old,
                                             float* dst, double* __restrict sum_new,
                                             double* __restrict sum_old, int n) {
  for (int i = 0; i < n; ++i) {
    const double out_old = leaving_old[i];
    sum_new[i] += static_cast<double>(e[i]) - leaving_new[i];
    sum_old[i] += static_cast<double>(entering_old[i]) - out_old;
    dst[i] = e[i];
  }
}

AUTOTELIC_PROGRESS_KERNEL void progress_map(const double* __restrict sum_old,
                                            const double* __restrict sum_new, float* __restrict out, int n,
                                            double inv_theta) {
  for (int i = 0; i < n; ++i) out[i] = static_cast<float>((sum_old[i] - sum_new[i]) * inv_theta);
}

}  // namespace autotelic::learn
