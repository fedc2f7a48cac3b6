// A trained policy rolled out on the cart-pole without learning or exploration: what
// `cac render --policy` draws. One epoch of the trial protocol (run_epoch), recorded per step.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "cac/core/agent.h"
#include "cac/sim/cartpole_types.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/cartpole_trial.h"

namespace cac::tasks {

// Steps of a roll-out at most (each kept in memory, one sample each): a bit over 5 hours at
// dt 0.02 s; beyond it a render would run for days.
inline constexpr long long kMaxRolloutSteps = 1'000'000;

// One control step of a roll-out.
struct RolloutSample {
  double t = 0.0;              // step index times dt [s] (no accumulated rounding)
  sim::CartPoleState state{};  // the state the agent observed
  double value = 0.0;          // the agent's value V after acting
  double action = 0.0;         // force [N] or acceleration [m/s^2] applied from t on; 0 at the end
};

// The input at action +-1: the task's acceleration [m/s^2] or force [N] limit.
double action_max(const CartPoleTaskParams& task);

// Rolls `agent` out on `task` at control step `dt` [s] for `seconds` (the task's success rule
// off, so the whole duration runs unless the pole falls or the cart leaves the track) with
// exploration off, from the start state `seed` draws. Throws UsageError if the agent does not
// observe what the task gives, or if seconds / dt exceeds kMaxRolloutSteps.
std::vector<RolloutSample> roll_out_policy(core::Agent& agent, CartPoleTaskParams task, double dt,
                                           double seconds, std::uint64_t seed);

// Episodes of an evaluation at most (`cac evaluate --episodes`): its bootstrap draws
// kBootstrapResamples means of this many returns.
inline constexpr int kMaxEvaluationEpisodes = 100'000;

// Episode k (1-based) of an evaluation of `agent` on `task` at control step `dt` [s]: one
// epoch of the task's own protocol (it ends at the task's success time, a failure or the track's
// end) from the start state epoch_seed(seed, k) draws, with exploration off. The actor then
// emits its mean output and keeps its traces clear, so it does not learn: the result depends on
// the saved weights and k alone, not on the episodes before (a critic may still update its own
// weights, which no action reads). Throws UsageError if the agent does not observe what the task
// gives.
EpochRecord evaluate_episode(core::Agent& agent, const CartPoleTaskParams& task, double dt,
                             std::uint64_t seed, int k);

struct PolicyEvaluation {
  std::vector<double> returns;     // summed reward of each episode, in order
  std::vector<long long> lengths;  // its control steps
};

// Episodes 1..episodes of evaluate_episode; `after_episode` (optional) runs after each, e.g. to
// poll for an interrupt. Throws UsageError for episodes outside 1..kMaxEvaluationEpisodes.
PolicyEvaluation evaluate_policy(core::Agent& agent, const CartPoleTaskParams& task, double dt,
                                 int episodes, std::uint64_t seed,
                                 const std::function<void()>& after_episode = {});

}  // namespace cac::tasks
