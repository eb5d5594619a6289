// SPDX-License-Identifier: MIT
#pragma once
// Kernels that vectorise are compiled for three instruction sets, and the
// CPU picks one at run time (Debian's baseline x86-64 has no AVX2):
//   x86-64-v4 (AVX-512), with 256-bit vectors: AVX-512's masks and 32
//     registers without the clock drop of 512-bit vectors (measured here:
//     two runs side by side with 512-bit kernels were each 60% slower than
//     one alone; with 256-bit ones, as fast);
//   x86-64-v3 (AVX2);
//   the baseline (SSE2).
// All three do the same IEEE operations in the same order (no contraction:
// -ffp-contract=off), so they give the same bits; test_threads checks it.
// OVALDEM_SIMD=baseline|avx2|avx512 in the environment asks for a level
// below the CPU's (for that test); a level the CPU lacks is refused.
//
// A kernel is written once, its body the macro's last argument (so that
// each clone gets the body itself, its `_Pragma("omp simd")` included: a
// body in a function of its own, inlined into the clones, is lowered for
// the baseline first and its loops then stay scalar):
//   OVALDEM_SIMD_KERNEL(void, scale, (double* x, std::size_t n), (x, n), {
//     _Pragma("omp simd") for (std::size_t i = 0; i < n; ++i) x[i] *= 2.0;
//   })
// defines `scale` (the dispatcher) and one clone per level.

namespace ovaldem::solver::simd {

enum class Level { kBaseline = 0, kAvx2 = 1, kAvx512 = 2 };

// The level the kernels run at, decided once per process.
Level level();
const char* name(Level level);

}  // namespace ovaldem::solver::simd

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define OVALDEM_SIMD_KERNEL(ret, name, params, args, ...)                                            \
  __attribute__((target("arch=x86-64-v4,prefer-vector-width=256"))) ret name##_v4 params __VA_ARGS__ \
      __attribute__((target("arch=x86-64-v3")))                                                      \
      ret name##_v3 params __VA_ARGS__ ret name##_v1 params __VA_ARGS__ ret name params {            \
    switch (::ovaldem::solver::simd::level()) {                                                      \
      case ::ovaldem::solver::simd::Level::kAvx512:                                                  \
        return name##_v4 args;                                                                       \
      case ::ovaldem::solver::simd::Level::kAvx2:                                                    \
        return name##_v3 args;                                                                       \
      default:                                                                                       \
        return name##_v1 args;                                                                       \
    }                                                                                                \
  }
#else
#define OVALDEM_SIMD_KERNEL(ret, name, params, args, ...) ret name params __VA_ARGS__
#endif
