// A trained policy rolled out on the cart-pole without learning or exploration: what
// `cac render --policy` draws. One epoch of the trial protocol (run_epoch), recorded per step.
#pragma once

#include <cstdint>
#include <vector>

#include "core/agent.h"
#include "sim/cartpole_types.h"
#include "tasks/cartpole/cartpole_task.h"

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

}  // namespace cac::tasks
