// The analytic vector env's environments held as arrays (a structure of arrays): a step advances
// every cart-pole in one pass of sim::step_analytic, then applies the task's rules (failure,
// time-out, reward, scaled observation with its noise) in one loop, with no call per
// environment. Each environment is what an EnvCore over the same task would be, bit for bit
// (tests/python test_vector.py); configurations this does not cover (see supports) step one
// EnvCore per environment instead.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "base/rng.h"
#include "tasks/cartpole/cartpole_task.h"

namespace cac::python {

// Where a step writes environment i's results: obs row i (observation_dim values), rewards[i],
// terminated[i], truncated[i].
struct StepOutputs {
  double* obs;
  double* rewards;
  bool* terminated;
  bool* truncated;
};

class AnalyticBatch {
 public:
  // The analytic engine with the scaled observation (any integrator, actuation, substeps,
  // friction, track, reward, noise, free joint).
  static bool supports(const tasks::CartPoleTaskParams& p);

  // n environments of the task (validated as CartPoleTask validates it; throws UsageError).
  AnalyticBatch(std::size_t n, const tasks::CartPoleTaskParams& params, double dt);

  std::size_t size() const { return done_.size(); }
  int observation_dim() const { return dim_; }
  int episode(std::size_t i) const { return episode_[i]; }

  // EnvCore::reset(seed, nullopt) of environment i: a seed restarts its episode count from that
  // root; none starts its next episode. Writes its first observation to obs.
  void reset(std::size_t i, std::optional<std::uint64_t> seed, double* obs);

  // One step of environments [begin, end), actions[i] finite (checked by the caller), with
  // Gymnasium's next-step autoreset: an environment whose episode ended at the previous step
  // restarts instead (its action ignored, reward 0, neither flag). Throws RuntimeFailure for a
  // state that stops being finite (as CartPoleTask::step); the batch then needs a reset.
  // Environments of disjoint ranges may step on different threads.
  void step(std::size_t begin, std::size_t end, const double* actions, const StepOutputs& out);

 private:
  void observe(std::size_t i, double* obs);
  double origin(std::size_t i) const;

  tasks::CartPoleTaskParams params_;
  double dt_;
  double physics_h_;
  long long success_steps_;
  double fail_theta_rad_;
  double input_max_;  // [N] or [m/s^2] at action +-1
  int dim_;
  // Per environment: the cart-pole's state, its epoch's start x, the step count and the
  // episode protocol of EnvCore (root seed, episodes since it, the episode's end).
  std::vector<double> x_, x_dot_, theta_, theta_dot_, start_x_, input_;
  std::vector<long long> steps_;
  std::vector<Rng> rng_;
  std::vector<std::uint64_t> root_;
  std::vector<int> episode_;
  std::vector<unsigned char> seeded_, done_;
};

}  // namespace cac::python
