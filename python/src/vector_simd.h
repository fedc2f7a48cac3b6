// Which SIMD kernel the analytic vector env's loops run: generic x86-64 (SSE2), AVX2 + FMA or
// AVX-512, compiled side by side in one build through function target attributes and chosen at
// run time by what the CPU supports, so the one build runs on every x86-64 (other
// architectures: the generic kernel, compiled for their own baseline).
#pragma once

#include <optional>
#include <string_view>

namespace cac::python {

enum class Simd { Generic, Avx2, Avx512 };

std::string_view simd_name(Simd s);
std::optional<Simd> parse_simd(std::string_view name);
// Whether this CPU and its operating system run the kernel (libgcc reads CPUID and XCR0).
bool simd_supported(Simd s);
// The widest supported kernel.
Simd best_simd();

}  // namespace cac::python

// The attributes of the AVX2 and AVX-512 kernels' functions. GCC takes a preferred vector width
// (its generic tuning would use 256 bits of AVX-512's 512); clang has no such option.
#if defined(__x86_64__) && !defined(__clang__)
#define CAC_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define CAC_TARGET_AVX512 \
  __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,fma,prefer-vector-width=512")))
#elif defined(__x86_64__)
#define CAC_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define CAC_TARGET_AVX512 __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,fma")))
#endif
