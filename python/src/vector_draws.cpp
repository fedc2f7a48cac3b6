// The restarts' draws of the analytic vector env, for each SIMD kernel (see vector_fast.h).
// Compiled with -ffp-contract=off and nothing else of vector_fast.cpp's: Rng's inline functions
// must be inlined here (with other floating-point options GCC would call them instead), and no
// multiply-add of uniform() may be fused, so every kernel gives the scalar generator's bits.
#include "vector_fast.h"

#include "cac/base/rng.h"

namespace cac::python {

namespace {

// tasks::epoch_seed (cartpole_trial.cpp) spelled out, so that the loop computes it in its lanes
// instead of calling it: derive_seed with the tag of "cartpole.epoch", whose last step mixes the
// episode number (plus derive_seed's constant) into the value after the tag. test_vector.py
// compares every restart with single environments, which call tasks::epoch_seed.
const std::uint64_t kEpochTag = hash_tag("cartpole.epoch");
constexpr std::uint64_t kDeriveTagOffset = 0x632BE59BD9B4E019ULL;  // derive_seed's

[[gnu::always_inline]] inline std::uint64_t seed_of(std::uint64_t prefix, std::uint64_t episode) {
  std::uint64_t s = prefix ^ (episode + kDeriveTagOffset);
  return splitmix64(s);
}

// CartPoleTask::reset's draws and AnalyticBatch::observe for each restart of the block: each
// lane's Rng lives in registers (its array is scalarized), so the loop vectorizes where the
// instruction set has 64-bit multiplies and conversions (AVX-512; AVX2 lacks the conversion).
template <bool kCart, bool kWords>
[[gnu::always_inline]] inline void draw_loop(
    const RestartDraws d, std::size_t r, const std::uint64_t* __restrict prefix,
    const std::uint64_t* __restrict episode, std::uint64_t* __restrict w0,
    std::uint64_t* __restrict w1, std::uint64_t* __restrict w2, std::uint64_t* __restrict w3,
    double* __restrict x, double* __restrict x_dot, double* __restrict theta,
    double* __restrict theta_dot, double* __restrict o0, double* __restrict o1,
    double* __restrict o2, double* __restrict o3) {
  for (std::size_t j = 0; j < r; ++j) {
    Rng rng(seed_of(prefix[j], episode[j]));
    // Draw order is CartPoleTask::reset's: theta, x, x_dot, theta_dot.
    const double th = d.theta_mean + rng.uniform(-d.theta_range, d.theta_range);
    const double xs = rng.uniform(-d.x_range, d.x_range);
    const double xd = rng.uniform(-d.x_dot_range, d.x_dot_range);
    const double td = rng.uniform(-d.theta_dot_range, d.theta_dot_range);
    if constexpr (kWords) {
      const RngState st = rng.state();
      w0[j] = st.words[0];
      w1[j] = st.words[1];
      w2[j] = st.words[2];
      w3[j] = st.words[3];
    }
    x[j] = xs;
    x_dot[j] = xd;
    theta[j] = th;
    theta_dot[j] = td;
    if constexpr (kCart) {
      o0[j] = (xs - (d.relative ? xs : 0.0)) / d.x_scale;
      o1[j] = xd / d.x_dot_scale;
      o2[j] = th / d.theta_scale;
      o3[j] = td / d.theta_dot_scale;
    } else {
      o0[j] = th / d.theta_scale;
      o1[j] = td / d.theta_dot_scale;
    }
  }
}

template <bool kCart, bool kWords>
[[gnu::always_inline]] inline void draws_of(const RestartDraws& d, const RestartBlock& b) {
  const auto& w = b.words;
  const auto& o = b.obs;
  draw_loop<kCart, kWords>(d, b.r, b.prefix, b.episode, w[0], w[1], w[2], w[3], b.x, b.x_dot,
                           b.theta, b.theta_dot, o[0], o[1], o[2], o[3]);
}

[[gnu::always_inline]] inline void draws(const RestartDraws& d, const RestartBlock& b) {
  const bool words = b.words[0] != nullptr;
  if (d.observe_cart) {
    words ? draws_of<true, true>(d, b) : draws_of<true, false>(d, b);
  } else {
    words ? draws_of<false, true>(d, b) : draws_of<false, false>(d, b);
  }
}

void draws_generic(const RestartDraws& d, const RestartBlock& b) { draws(d, b); }
#ifdef CAC_TARGET_AVX2
CAC_TARGET_AVX2 void draws_avx2(const RestartDraws& d, const RestartBlock& b) { draws(d, b); }
CAC_TARGET_AVX512 void draws_avx512(const RestartDraws& d, const RestartBlock& b) { draws(d, b); }
#endif

}  // namespace

std::uint64_t epoch_prefix(std::uint64_t root) { return derive_seed(root, {kEpochTag}); }

std::uint64_t epoch_seed_of(std::uint64_t prefix, std::uint64_t episode) {
  return seed_of(prefix, episode);
}

void restart_draws(Simd simd, const RestartDraws& d, const RestartBlock& b) {
#ifdef CAC_TARGET_AVX2
  if (simd == Simd::Avx512) return draws_avx512(d, b);
  if (simd == Simd::Avx2) return draws_avx2(d, b);
#endif
  draws_generic(d, b);
}

}  // namespace cac::python
