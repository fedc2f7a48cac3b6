// The analytic vector env's auto-resets (see vector_batch.h): what the vector passes leave out
// of a step (the cos-theta reward, the observation noise) and the environments that restart,
// found by their bits and drawn together (vector_draws.cpp). Every rule is
// tasks::CartPoleTask's and EnvCore's, in the same arithmetic and the same order of random
// draws per environment; test_vector.py compares the two bit for bit.
#include "vector_batch.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "numpy_io.h"

namespace cac::python {

// This thread's scratch (not on the stack of a Python thread), its address returned by a call:
// in a shared library the compiler would otherwise call __tls_get_addr at each use of the
// thread_local, once per restart.
[[gnu::noinline]] AnalyticBatch::Restarts& AnalyticBatch::restarts_scratch() {
  static thread_local Restarts r;
  return r;
}

// EnvCore::reset(nullopt)'s root seed for an environment that restarts without one (reset()
// gives every environment one, so this runs only for a batch stepped before its reset).
void AnalyticBatch::seed_restarts(std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    if (restart_[i] != 0.0 && seeded_[i] == 0) {
      prefix_[i] = epoch_prefix(entropy_seed());
      seeded_[i] = 1;  // unseeded_ is reset()'s count (steps may run on several threads)
    }
  }
}

// The cos-theta reward and the observation noise (each environment's own generator: the order
// across environments does not matter) of the environments that do not restart, then the
// restarts.
void AnalyticBatch::finish(std::size_t begin, std::size_t end, const StepOutputs& out) {
  const auto& p = params_;
  const auto dim = static_cast<std::size_t>(dim_);
  const bool cos_reward = p.reward == tasks::RewardKind::CosTheta;
  const bool noisy = p.obs_noise_std > 0.0;
  if (cos_reward || noisy) {
    for (std::size_t i = begin; i < end; ++i) {
      if (restart_[i] != 0.0) continue;
      if (cos_reward && !out.terminated[i]) out.rewards[i] = std::cos(theta_[i]) * dt_;
      if (noisy) add_noise(i, out.obs + i * dim);
    }
  }
  if (unseeded_ != 0) seed_restarts(begin, end);
  // The restarts, found by their bits (a few in a hundred environments restart per step: a
  // branch per environment would mispredict on each of them), each with its root's prefix and
  // its next episode's number, then drawn together.
  // Blocks of 256 environments scanned, their restarts gathered until the scratch is full:
  // drawn in fewer calls, so fewer unused lanes of the last vector (BENCHMARKS.md).
  constexpr std::size_t kBlock = 256;
  static_assert(kRestarts % kBlock == 0);
  constexpr std::size_t kWords = kBlock / 64;
  std::uint64_t words[kWords];
  Restarts& r = restarts_scratch();
  std::size_t count = 0;
  std::uint64_t* const episode = episode_.data();
  const std::uint64_t* const prefix = prefix_.data();
  for (std::size_t b = begin; b < end; b += kBlock) {
    const std::size_t m = std::min(kBlock, end - b);
    if (count + m > kRestarts) {
      restart(r, count, out);
      count = 0;
    }
    restart_words(simd_, m, &restart_[b], words);
    for (std::size_t w = 0; w * 64 < m; ++w) {
      for (std::uint64_t bits = words[w]; bits != 0; bits &= bits - 1) {
        const std::size_t i = b + w * 64 + static_cast<std::size_t>(std::countr_zero(bits));
        r.index[count] = i;
        r.prefix[count] = prefix[i];
        r.episode[count] = ++episode[i];
        ++count;
      }
    }
  }
  restart(r, count, out);
}

// EnvCore::reset(nullopt) of r.index[0, count), as reset() does it one at a time.
void AnalyticBatch::restart(Restarts& r, std::size_t count, const StepOutputs& out) {
  if (count == 0) return;
  const bool noisy = params_.obs_noise_std > 0.0;
  auto& w = r.words;
  // Draws in whole vectors (of up to 8 lanes: a block has some tens of restarts, and a scalar
  // remainder of up to 7 would cost as much as the vectors), the lanes beyond count drawn from
  // zeros and left unread.
  const std::size_t lanes = (count + 7) / 8 * 8;
  static_assert(kRestarts % 8 == 0);
  for (std::size_t j = count; j < lanes; ++j) {
    r.prefix[j] = 0;
    r.episode[j] = 0;
  }
  restart_draws(simd_, draws_,
                {lanes,
                 r.prefix.data(),
                 r.episode.data(),
                 {noisy ? w[0].data() : nullptr, w[1].data(), w[2].data(), w[3].data()},
                 r.x.data(),
                 r.x_dot.data(),
                 r.theta.data(),
                 r.theta_dot.data(),
                 {r.obs[0].data(), r.obs[1].data(), r.obs[2].data(), r.obs[3].data()}});
  const bool fast = precision_ == Precision::Fast;
  if (dim_ == 4) {
    fast ? place<4, true>(r, count, out) : place<4, false>(r, count, out);
  } else {
    fast ? place<2, true>(r, count, out) : place<2, false>(r, count, out);
  }
  // Each environment's noise from its own generator, after its draws (the order across
  // environments does not matter).
  if (noisy) {
    const auto dim = static_cast<std::size_t>(dim_);
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t i = r.index[j];
      Rng& rng = rng_[i];
      rng.set_state({{w[0][j], w[1][j], w[2][j], w[3][j]}, rng.state().spare, false});
      add_noise(i, out.obs + i * dim);
    }
  }
}

// The restarts' draws into their environments. The fast loop has already zeroed their step
// counts, ends and rewards, and so their flags (kFast); the exact pass has not.
template <std::size_t kDim, bool kFast>
void AnalyticBatch::place(const Restarts& r, std::size_t count, const StepOutputs& out) {
  // Through raw pointers: the stores below cannot alias the vectors' own pointers.
  double* const x = x_.data();
  double* const x_dot = x_dot_.data();
  double* const theta = theta_.data();
  double* const theta_dot = theta_dot_.data();
  double* const start_x = start_x_.data();
  double* const steps = steps_.data();
  double* const ended = ended_.data();
  double* const obs = out.obs;
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t i = r.index[j];
    x[i] = r.x[j];
    x_dot[i] = r.x_dot[j];
    theta[i] = r.theta[j];
    theta_dot[i] = r.theta_dot[j];
    start_x[i] = r.x[j];
    double* o = obs + i * kDim;
    for (std::size_t k = 0; k < kDim; ++k) o[k] = r.obs[k][j];
    if constexpr (!kFast) {
      steps[i] = 0.0;
      ended[i] = 0.0;
      out.rewards[i] = 0.0;
      out.terminated[i] = false;
      out.truncated[i] = false;
    }
  }
}

}  // namespace cac::python
