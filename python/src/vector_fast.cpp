// The fused fast step of the analytic vector env, the loops beside it and the run-time choice of
// kernel (see vector_fast.h, vector_simd.h). Compiled with -ffp-contract=off: the only fused
// multiply-adds are the explicit ones of sim/fast_cartpole.h (std::fma: an instruction in the
// AVX2 and AVX-512 kernels, libm's correctly rounded fma in the generic one, the same bits), so
// every kernel agrees bit for bit; and with -fno-trapping-math, without which the
// compiler keeps a comparison made under a condition behind a branch, so the loop of the rules
// would not vectorize (no code here reads the floating-point exception flags; no value
// changes). The restarts' draws are in vector_draws.cpp, compiled without it: the generator's
// inline functions are compiled with the default and would not be inlined into code without.
#include "vector_fast.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace cac::python {

namespace {

using sim::CartPoleState;
using sim::fast::SinCos;

// Environments per block: libm's sines of a block's far angles (16 KiB) stay in the first-level
// cache. 1,024 rather than 256: 2.5% less time per env-step at 4,096 environments (fewer calls
// and loop heads per step; 4,096 gave no more within the noise: BENCHMARKS.md).
constexpr std::size_t kBlock = 1024;
constexpr std::uint64_t kExponentBits = 0x7ff0000000000000U;

// The angle's sine and cosine: the polynomial, or (kLibm) libm's precomputed ones where the
// angle is beyond the polynomial's range (or not finite).
template <bool kFma, bool kLibm>
[[gnu::always_inline]] inline SinCos angle_trig(double theta, const double* libm_sin,
                                                const double* libm_cos, std::size_t i) {
  const SinCos p = sim::fast::sincos<kFma>(theta);
  if constexpr (kLibm) {
    const double ls = libm_sin[i];  // loaded whatever the angle: no load under a condition
    const double lc = libm_cos[i];
    const bool far = !(std::abs(theta) <= sim::fast::kSinCosMaxArg);
    return {far ? ls : p.sin, far ? lc : p.cos};
  } else {
    return p;
  }
}

// One physics step of a cart-pole under action a (clamped to [-1, 1], as CartPoleTask does:
// for the finite actions the caller passes, min and max give std::clamp's value in two
// instructions instead of its comparisons and blends).
template <bool kFma, bool kSemi, bool kForce>
[[gnu::always_inline]] inline CartPoleState move(const FastTask& t, const CartPoleState& s,
                                                 double a, SinCos sc) {
  const double u = t.input_max * std::min(std::max(a, -1.0), 1.0);
  const sim::CartPoleAccel acc =
      kForce ? sim::fast::accel_force<kFma>(t.k, s.x_dot, s.theta_dot, u, sc)
             : sim::fast::accel_prescribed<kFma>(t.k, s.theta_dot, u, sc);
  return sim::fast::euler<kFma, kSemi>(s, t.h, acc);
}

// A physics step of m environments (a substep before the last). Every value is loaded
// unconditionally and selected, never loaded under a condition: the loop has no branch, so the
// compiler vectorizes it.
template <bool kFma, bool kSemi, bool kForce, bool kLibm>
[[gnu::always_inline]] inline void physics_loop(
    const FastTask t, std::size_t m, double* __restrict x, double* __restrict x_dot,
    double* __restrict theta, double* __restrict theta_dot, const double* __restrict actions,
    const double* __restrict libm_sin, const double* __restrict libm_cos) {
  for (std::size_t i = 0; i < m; ++i) {
    const CartPoleState s{x[i], x_dot[i], theta[i], theta_dot[i]};
    const CartPoleState n = move<kFma, kSemi, kForce>(
        t, s, actions[i], angle_trig<kFma, kLibm>(s.theta, libm_sin, libm_cos, i));
    x[i] = n.x;
    x_dot[i] = n.x_dot;
    theta[i] = n.theta;
    theta_dot[i] = n.theta_dot;
  }
}

// The last physics step with the task's rules (AnalyticBatch's exact rules pass, with
// reciprocals for the observation's scales). An environment that restarts moves too (its state
// and observation are replaced afterwards); its step count, end and reward are zeroed here, so
// that the restart does not scatter them. Returns nonzero if an environment that did not
// restart has a state that is not finite (integer bits: a floating-point sum would not
// vectorize in order), bit 0 if an angle is beyond sim::fast::kSinCosMaxArg. kRelative: the track's
// origin is the episode's start x (else start_x is not read).
template <bool kFma, bool kSemi, bool kForce, bool kCart, bool kRelative, bool kLibm>
[[gnu::always_inline]] inline std::uint64_t step_loop(
    const FastTask t, std::size_t m, double* __restrict x, double* __restrict x_dot,
    double* __restrict theta, double* __restrict theta_dot, const double* __restrict start_x,
    const double* __restrict actions, double* __restrict steps, double* __restrict ended,
    double* __restrict restart, double* __restrict obs, double* __restrict rewards,
    const double* __restrict libm_sin, const double* __restrict libm_cos) {
  constexpr std::size_t kDim = kCart ? 4 : 2;
  std::uint64_t not_finite = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double rs = ended[i] != 0.0 ? 1.0 : 0.0;  // a double: a bool would not vectorize
    const CartPoleState s{x[i], x_dot[i], theta[i], theta_dot[i]};
    const CartPoleState n = move<kFma, kSemi, kForce>(
        t, s, actions[i], angle_trig<kFma, kLibm>(s.theta, libm_sin, libm_cos, i));
    x[i] = n.x;
    x_dot[i] = n.x_dot;
    theta[i] = n.theta;
    theta_dot[i] = n.theta_dot;
    restart[i] = rs;
    const double count = steps[i] + 1.0;
    steps[i] = rs != 0.0 ? 0.0 : count;
    // NaN when one of the four is infinite or NaN (or their sum overflows: the caller then
    // finds every state finite and goes on).
    const double probe = ((n.x + n.x_dot) + (n.theta + n.theta_dot)) * 0.0;
    // The exponent bits of a NaN are all set, those of +-0 none: an OR of bits, no comparison
    // to count (SSE2 could not turn one into a 64-bit integer).
    not_finite |= std::bit_cast<std::uint64_t>(rs != 0.0 ? 0.0 : probe) & kExponentBits;
    // Bit 0 (no exponent bit): an angle the next step's polynomial may not take.
    not_finite |= static_cast<std::uint64_t>(!(std::abs(n.theta) <= sim::fast::kSinCosMaxArg));
    const double dx = kRelative ? n.x - start_x[i] : n.x;
    const bool failed = (std::abs(n.theta) > t.fail_theta) | (std::abs(dx) > t.fail_x);
    const bool timed_out = !failed & (count >= t.success_steps);
    const double reward = failed ? t.reward_fail : t.reward_step;
    const double end = failed ? 1.0 : (timed_out ? 2.0 : 0.0);
    rewards[i] = rs != 0.0 ? 0.0 : reward;
    ended[i] = rs != 0.0 ? 0.0 : end;
    double* o = obs + i * kDim;
    if constexpr (kCart) {
      o[0] = dx * t.inv_x_scale;
      o[1] = n.x_dot * t.inv_x_dot_scale;
    }
    o[kDim - 2] = n.theta * t.inv_theta_scale;
    o[kDim - 1] = n.theta_dot * t.inv_theta_dot_scale;
  }
  return not_finite;
}

// How many angles of [0, m) the polynomial does not take.
[[gnu::always_inline]] inline std::int64_t far_count(std::size_t m,
                                                     const double* __restrict theta) {
  std::int64_t far = 0;
  for (std::size_t i = 0; i < m; ++i) {
    far += static_cast<std::int64_t>(!(std::abs(theta[i]) <= sim::fast::kSinCosMaxArg));
  }
  return far;
}

// The flags of ended (1 failed, 2 timed out) as bools. A loop of its own: in the step loop the
// one-byte stores would make the compiler take 64 environments per iteration (the vector
// length of bytes), more values than the registers hold.
[[gnu::always_inline]] inline void flag_loop(std::size_t m, const double* __restrict ended,
                                             bool* __restrict terminated,
                                             bool* __restrict truncated) {
  for (std::size_t i = 0; i < m; ++i) {
    terminated[i] = ended[i] == 1.0;
    truncated[i] = ended[i] == 2.0;
  }
}

// Copies [0, n) and counts the numbers that are not finite (x * 0 is NaN exactly for them).
[[gnu::always_inline]] inline std::size_t copy_loop(std::size_t n, const double* __restrict from,
                                                    double* __restrict to) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = from[i];
    to[i] = v;
    const double probe = v * 0.0;
    bad += static_cast<std::size_t>(probe != probe);
  }
  return bad;
}

// Bit k of word w set if restart[64 w + k] != 0, for [0, m).
[[gnu::always_inline]] inline void restart_bits(std::size_t m, const double* __restrict restart,
                                                std::uint64_t* __restrict words) {
  for (std::size_t w = 0; w * 64 < m; ++w) {
    const std::size_t k_end = std::min<std::size_t>(64, m - w * 64);
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < k_end; ++k) {
      bits |= static_cast<std::uint64_t>(restart[w * 64 + k] != 0.0) << k;
    }
    words[w] = bits;
  }
}

using StepFn = std::uint64_t (*)(const FastTask&, const FastBlock&, const double*, const double*);
using PhysicsFn = void (*)(const FastTask&, const FastBlock&, const double*, const double*);
using FarFn = std::int64_t (*)(std::size_t, const double*);
using BitsFn = void (*)(std::size_t, const double*, std::uint64_t*);
using FlagsFn = void (*)(std::size_t, const double*, bool*, bool*);
using CopyFn = std::size_t (*)(std::size_t, const double*, double*);

// The loops of one kernel (kFma true for every kernel: see the file's head); each function
// compiled for the kernel's instruction set by the attribute of the struct that instantiates it.
template <bool kFma, bool kSemi, bool kForce, bool kCart, bool kRelative, bool kLibm>
struct Loops {
  [[gnu::always_inline]] static std::uint64_t step(const FastTask& t, const FastBlock& b,
                                                   const double* ls, const double* lc) {
    return step_loop<kFma, kSemi, kForce, kCart, kRelative, kLibm>(
        t, b.m, b.x, b.x_dot, b.theta, b.theta_dot, b.start_x, b.actions, b.steps, b.ended,
        b.restart, b.obs, b.rewards, ls, lc);
  }
  [[gnu::always_inline]] static void physics(const FastTask& t, const FastBlock& b,
                                             const double* ls, const double* lc) {
    physics_loop<kFma, kSemi, kForce, kLibm>(t, b.m, b.x, b.x_dot, b.theta, b.theta_dot, b.actions,
                                             ls, lc);
  }
};

// A kernel's functions, each compiled for the instruction set of the attribute ATTR (none: the
// build's baseline). One macro for the three: they differ by the attribute alone (which cannot
// be parenthesized, hence the NOLINT).
// The kernel macro keeps its aligned backslashes (.clang-format does not align them, so that a
// registry's new line is one line: core/critics/registry.cpp).
// clang-format off
// NOLINTBEGIN(bugprone-macro-parentheses)
#define CAC_FAST_KERNEL(NAME, ATTR)                                                         \
  template <bool kSemi, bool kForce, bool kCart, bool kRelative, bool kLibm>                \
  struct NAME {                                                                             \
    using L = Loops<true, kSemi, kForce, kCart, kRelative, kLibm>;                          \
    ATTR static std::uint64_t step(const FastTask& t, const FastBlock& b, const double* ls, \
                                   const double* lc) {                                      \
      return L::step(t, b, ls, lc);                                                         \
    }                                                                                       \
    ATTR static void physics(const FastTask& t, const FastBlock& b, const double* ls,       \
                             const double* lc) {                                            \
      L::physics(t, b, ls, lc);                                                             \
    }                                                                                       \
    ATTR static std::int64_t far(std::size_t m, const double* theta) {                      \
      return far_count(m, theta);                                                           \
    }                                                                                       \
    ATTR static void bits(std::size_t m, const double* restart, std::uint64_t* words) {     \
      restart_bits(m, restart, words);                                                      \
    }                                                                                       \
    ATTR static void flags(std::size_t m, const double* ended, bool* terminated,            \
                           bool* truncated) {                                               \
      flag_loop(m, ended, terminated, truncated);                                           \
    }                                                                                       \
    ATTR static std::size_t copy(std::size_t n, const double* from, double* to) {           \
      return copy_loop(n, from, to);                                                        \
    }                                                                                       \
  };
// NOLINTEND(bugprone-macro-parentheses)
// clang-format on

CAC_FAST_KERNEL(Generic, )
#ifdef CAC_TARGET_AVX2
CAC_FAST_KERNEL(Avx2, CAC_TARGET_AVX2)
CAC_FAST_KERNEL(Avx512, CAC_TARGET_AVX512)
#endif
#undef CAC_FAST_KERNEL

// One kernel's functions for every configuration: step[semi][force][cart][relative][libm],
// physics[semi][force][libm].
struct Kernel {
  StepFn step[2][2][2][2][2];
  PhysicsFn physics[2][2][2];
  FarFn far;
  BitsFn bits;
  FlagsFn flags;
  CopyFn copy;
};

template <template <bool, bool, bool, bool, bool> class K, int kIndex = 0>
constexpr void fill(Kernel& k) {
  constexpr bool kSemi = (kIndex & 16) != 0;
  constexpr bool kForce = (kIndex & 8) != 0;
  constexpr bool kCart = (kIndex & 4) != 0;
  constexpr bool kRelative = (kIndex & 2) != 0;
  constexpr bool kLibm = (kIndex & 1) != 0;
  k.step[kSemi][kForce][kCart][kRelative][kLibm] = &K<kSemi, kForce, kCart, kRelative, kLibm>::step;
  if constexpr (!kCart && !kRelative) {
    k.physics[kSemi][kForce][kLibm] = &K<kSemi, kForce, false, false, kLibm>::physics;
  }
  if constexpr (kIndex == 0) {
    k.far = &K<false, false, false, false, false>::far;
    k.bits = &K<false, false, false, false, false>::bits;
    k.flags = &K<false, false, false, false, false>::flags;
    k.copy = &K<false, false, false, false, false>::copy;
  }
  if constexpr (kIndex < 31) fill<K, kIndex + 1>(k);
}

template <template <bool, bool, bool, bool, bool> class K>
constexpr Kernel kernel_of() {
  Kernel k{};
  fill<K>(k);
  return k;
}

constexpr Kernel kGeneric = kernel_of<Generic>();
#ifdef CAC_TARGET_AVX2
constexpr Kernel kAvx2 = kernel_of<Avx2>();
constexpr Kernel kAvx512 = kernel_of<Avx512>();
#endif

const Kernel& kernel(Simd s) {
#ifdef CAC_TARGET_AVX2
  if (s == Simd::Avx512) return kAvx512;
  if (s == Simd::Avx2) return kAvx2;
#endif
  return kGeneric;
}

FastBlock part(const FastBlock& b, std::size_t j, std::size_t m, std::size_t dim) {
  return {m,
          b.x + j,
          b.x_dot + j,
          b.theta + j,
          b.theta_dot + j,
          b.start_x + j,
          b.actions + j,
          b.steps + j,
          b.ended + j,
          b.restart + j,
          b.obs + j * dim,
          b.rewards + j,
          b.terminated + j,
          b.truncated + j};
}

}  // namespace

FastResult fast_step(Simd simd, const FastTask& t, int substeps, const FastBlock& b,
                     bool may_be_far) {
  const Kernel& k = kernel(simd);
  const std::size_t dim = t.observe_cart ? 4 : 2;
  std::uint64_t found = 0;
  // Not on the stack of a Python thread (whose size the script may set small).
  static thread_local double libm_sin[kBlock];
  static thread_local double libm_cos[kBlock];
  for (std::size_t j = 0; j < b.m; j += kBlock) {
    const FastBlock blk = part(b, j, std::min(kBlock, b.m - j), dim);
    for (int sub = 0; sub < substeps; ++sub) {
      const bool libm = (sub > 0 || may_be_far) && k.far(blk.m, blk.theta) != 0;
      if (libm) {
        for (std::size_t i = 0; i < blk.m; ++i) {
          const double th = blk.theta[i];
          const bool far = !(std::abs(th) <= sim::fast::kSinCosMaxArg);
          libm_sin[i] = far ? std::sin(th) : 0.0;
          libm_cos[i] = far ? std::cos(th) : 0.0;
        }
      }
      if (sub + 1 < substeps) {
        k.physics[t.semi_implicit][t.force][libm](t, blk, libm_sin, libm_cos);
      } else {
        found |= k.step[t.semi_implicit][t.force][t.observe_cart][t.relative][libm](
            t, blk, libm_sin, libm_cos);
      }
    }
    k.flags(blk.m, blk.ended, blk.terminated, blk.truncated);
  }
  return {(found & kExponentBits) != 0, (found & 1U) != 0};
}

std::size_t copy_finite(Simd simd, std::size_t n, const double* from, double* to) {
  return kernel(simd).copy(n, from, to);
}

void restart_words(Simd simd, std::size_t m, const double* restart, std::uint64_t* words) {
  kernel(simd).bits(m, restart, words);
}

}  // namespace cac::python
