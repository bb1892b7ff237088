#pragma once
// What the learners' kernels share (learn/srn.cpp, learn/actor_critic.cpp): the SIMD copies, the skip over
// the camera image's background, and the paper's bank sizes as compile-time constants.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <type_traits>

// Kernels are plain loops the compiler vectorises. On x86-64, GCC also builds AVX2 and AVX-512
// copies of them, chosen once at load time. Every copy gives the same bits: the loops fix the
// order of every sum, -ffp-contract=off forbids fused multiply-adds, and without -ffast-math the
// compiler may not reassociate. Define AUTOTELIC_NO_SIMD_CLONES to build the baseline copy only.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(AUTOTELIC_NO_SIMD_CLONES)
#define AUTOTELIC_KERNEL \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), flatten, noinline))
#else
#define AUTOTELIC_KERNEL
#endif

namespace autotelic::learn {

// Calls f(i, s[i]) for every nonzero s[i], in increasing i. The camera image is mostly background
// (exactly 0, docs/model.md Camera), so whole blocks of 16 are skipped after an integer test of their bits
// (sign bits masked: -0 counts as zero).
template <class F>
inline void for_each_nonzero(std::span<const float> s, F&& f) {
  constexpr std::size_t kBlock = 16;
  constexpr std::uint64_t kNoSigns = 0x7fffffff7fffffffULL;
  const std::size_t n = s.size();
  std::size_t i = 0;
  for (; i + kBlock <= n; i += kBlock) {
    std::uint64_t bits = 0;
    for (std::size_t l = 0; l < kBlock; l += 2) {
      std::uint64_t pair;
      std::memcpy(&pair, &s[i + l], sizeof pair);
      bits |= pair;
    }
    if ((bits & kNoSigns) == 0) continue;
    for (std::size_t l = 0; l < kBlock; ++l) {
      if (s[i + l] != 0.0f) f(i + l, s[i + l]);
    }
  }
  for (; i < n; ++i) {
    if (s[i] != 0.0f) f(i, s[i]);
  }
}

// Calls f(n) with n a compile-time constant when it is one of the paper's bank sizes (Mout 8, H 30,
// S and P 400), else with the int: the kernels are inlined into each case, and loops of a known length
// need no remainder branches. A speed choice only; every case computes the same thing.
template <class F>
inline void with_paper_size(int n, F&& f) {
  switch (n) {
    case 8:
      f(std::integral_constant<int, 8>{});
      return;
    case 30:
      f(std::integral_constant<int, 30>{});
      return;
    case 400:
      f(std::integral_constant<int, 400>{});
      return;
    default:
      f(n);
  }
}

}  // namespace autotelic::learn
