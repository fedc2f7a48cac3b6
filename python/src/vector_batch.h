// The analytic vector env's environments held as arrays (a structure of arrays): a step advances
// every cart-pole in one pass of sim::step_analytic, then applies the task's rules (failure,
// time-out, reward, scaled observation with its noise) in one loop, with no call per
// environment. Each environment is what an EnvCore over the same task would be, bit for bit
// (tests/python test_vector.py); configurations this does not cover (see supports) step one
// EnvCore per environment instead. With Precision::Fast the Euler integrators step through
// vector_fast.h's fused SIMD loop instead: within its bounds of those bits, not equal to them.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "cac/base/rng.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "vector_fast.h"

namespace cac::python {

// Where a step writes environment i's results: obs row i (observation_dim values), rewards[i],
// terminated[i], truncated[i].
struct StepOutputs {
  double* obs;
  double* rewards;
  bool* terminated;
  bool* truncated;
};

// Exact: each environment bit for bit an EnvCore; Fast: the fused loop (Euler integrators).
enum class Precision { Exact, Fast };

class AnalyticBatch {
 public:
  // The analytic engine with the scaled observation (any integrator, actuation, substeps,
  // friction, track, reward, noise, free joint).
  static bool supports(const tasks::CartPoleTaskParams& p);

  // n environments of the task (validated as CartPoleTask validates it; throws UsageError, as
  // it does for Precision::Fast with RK4). simd: the fast loop's kernel (supported by the CPU).
  AnalyticBatch(std::size_t n, const tasks::CartPoleTaskParams& params, double dt,
                Precision precision = Precision::Exact, Simd simd = Simd::Generic);

  std::size_t size() const { return ended_.size(); }
  int observation_dim() const { return dim_; }
  int episode(std::size_t i) const { return static_cast<int>(episode_[i]); }
  Precision precision() const { return precision_; }
  Simd simd() const { return simd_; }

  // EnvCore::reset(seed, nullopt) of environment i: a seed restarts its episode count from that
  // root; none starts its next episode. Writes its first observation to obs.
  void reset(std::size_t i, std::optional<std::uint64_t> seed, double* obs);

  // Before each step (of every range, on one thread): what the previous step found of the
  // angles, for the fast loop.
  void begin_step() {
    far_now_ = far_next_.exchange(false, std::memory_order_relaxed) || starts_far_;
  }

  // One step of environments [begin, end), actions[i] finite (checked by the caller), with
  // Gymnasium's next-step autoreset: an environment whose episode ended at the previous step
  // restarts instead (its action ignored, reward 0, neither flag). Throws RuntimeFailure for a
  // state that stops being finite (as CartPoleTask::step); the batch then needs a reset.
  // Environments of disjoint ranges may step on different threads.
  void step(std::size_t begin, std::size_t end, const double* actions, const StepOutputs& out);

 private:
  // The physics and the constant rules of [begin, end), exactly or by the fused loop; then the
  // rest (cos-theta reward, noise, restarts) for both.
  void step_exact(std::size_t begin, std::size_t end, const double* actions,
                  const StepOutputs& out);
  void step_fast(std::size_t begin, std::size_t end, const double* actions, const StepOutputs& out);
  void finish(std::size_t begin, std::size_t end, const StepOutputs& out);
  // Scratch of up to kRestarts restarts (one per thread that steps, 120 KiB): the restarts of a
  // block are drawn together, a vector's width of them per instruction (vector_restart.cpp).
  static constexpr std::size_t kRestarts = 1024;
  struct Restarts {
    std::array<std::size_t, kRestarts> index;
    std::array<std::uint64_t, kRestarts> prefix;
    std::array<std::uint64_t, kRestarts> episode;
    std::array<std::array<std::uint64_t, kRestarts>, 4> words;
    std::array<double, kRestarts> x, x_dot, theta, theta_dot;
    std::array<std::array<double, kRestarts>, 4> obs;
  };
  static Restarts& restarts_scratch();
  void restart(Restarts& r, std::size_t count, const StepOutputs& out);
  template <std::size_t kDim, bool kFast>
  void place(const Restarts& r, std::size_t count, const StepOutputs& out);
  void seed_restarts(std::size_t begin, std::size_t end);
  void throw_not_finite(std::size_t begin, std::size_t end) const;
  void observe(std::size_t i, double* obs);
  void add_noise(std::size_t i, double* obs);  // CartPoleTask's input noise, in index order
  double origin(std::size_t i) const;

  tasks::CartPoleTaskParams params_;
  double dt_;
  double physics_h_;
  long long success_steps_;
  double fail_theta_rad_;
  double input_max_;  // [N] or [m/s^2] at action +-1
  int dim_;
  Precision precision_;
  Simd simd_;
  FastTask fast_{};
  RestartDraws draws_{};
  // Per environment: the cart-pole's state, its epoch's start x, its input, and as doubles for
  // the vector pass the step count, how the last step ended (0 running, 1 failed, 2 timed out)
  // and whether this step restarts it; then EnvCore's episode protocol (root seed, episodes
  // since it).
  std::vector<double> x_, x_dot_, theta_, theta_dot_, start_x_, input_;
  std::vector<double> steps_, ended_, restart_;
  // Per environment, EnvCore's episode protocol as arrays (a restart reads a few numbers of
  // each, not a cache line of its own): the epoch_prefix of its root seed, the episodes since
  // that seed, whether it has one (unseeded_: how many have none, counted down by reset), and
  // its generator after the episode's draws (read by the observation noise alone, so kept only
  // with noise).
  std::vector<std::uint64_t> prefix_, episode_;
  std::vector<unsigned char> seeded_;
  std::size_t unseeded_ = 0;
  std::vector<Rng> rng_;
  // Whether an angle may be beyond the fast loop's polynomial (its range or NaN), so that it
  // checks each block first: at this step (far_now_: as the last step left them, or the
  // episode starts' range allows one, starts_far_) and at the next (far_next_, set by any
  // range's step).
  bool starts_far_ = true;
  bool far_now_ = true;
  std::atomic<bool> far_next_{true};
};

}  // namespace cac::python
