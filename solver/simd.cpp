// SPDX-License-Identifier: MIT
#include "solver/simd.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ovaldem::solver::simd {

namespace {

Level cpu_level() {
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return Level::kAvx512;
  if (__builtin_cpu_supports("x86-64-v3")) return Level::kAvx2;
#endif
  return Level::kBaseline;
}

Level chosen_level() {
  const Level cpu = cpu_level();
  const char* asked = std::getenv("OVALDEM_SIMD");
  if (!asked || !*asked) return cpu;
  const std::string a = asked;
  Level want;
  if (a == "baseline")
    want = Level::kBaseline;
  else if (a == "avx2")
    want = Level::kAvx2;
  else if (a == "avx512")
    want = Level::kAvx512;
  else
    throw std::invalid_argument("OVALDEM_SIMD=" + a + ": use baseline, avx2 or avx512");
  if (static_cast<int>(want) > static_cast<int>(cpu))
    throw std::invalid_argument("OVALDEM_SIMD=" + a + ": this CPU runs at most " + name(cpu));
  return want;
}

}  // namespace

Level level() {
  static const Level chosen = chosen_level();
  return chosen;
}

const char* name(Level level) {
  switch (level) {
    case Level::kAvx512:
      return "avx512";
    case Level::kAvx2:
      return "avx2";
    default:
      return "baseline";
  }
}

}  // namespace ovaldem::solver::simd
