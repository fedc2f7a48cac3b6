// The SIMD kernels' names and the run-time check of what this CPU runs (see vector_simd.h).
#include "vector_simd.h"

namespace cac::python {

std::string_view simd_name(Simd s) {
  switch (s) {
    case Simd::Generic:
      return "generic";
    case Simd::Avx2:
      return "avx2";
    case Simd::Avx512:
      return "avx512";
  }
  return "generic";
}

std::optional<Simd> parse_simd(std::string_view name) {
  for (const Simd s : {Simd::Generic, Simd::Avx2, Simd::Avx512}) {
    if (name == simd_name(s)) return s;
  }
  return std::nullopt;
}

bool simd_supported(Simd s) {
  if (s == Simd::Generic) return true;
#ifdef CAC_TARGET_AVX2
  // libgcc's checks include the operating system's support of the registers (XCR0).
  __builtin_cpu_init();
  if (s == Simd::Avx2) {
    return __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
  }
  return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512dq") != 0 &&
         __builtin_cpu_supports("avx512vl") != 0 && __builtin_cpu_supports("avx512bw") != 0 &&
         __builtin_cpu_supports("fma") != 0;
#else
  return false;
#endif
}

Simd best_simd() {
  for (const Simd s : {Simd::Avx512, Simd::Avx2}) {
    if (simd_supported(s)) return s;
  }
  return Simd::Generic;
}

}  // namespace cac::python
