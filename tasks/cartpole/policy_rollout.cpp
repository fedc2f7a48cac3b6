// The policy roll-out of `cac render --policy` (see policy_rollout.h).
#include "cac/tasks/cartpole/policy_rollout.h"

#include <algorithm>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/tasks/cartpole/cartpole_trial.h"

namespace cac::tasks {

double action_max(const CartPoleTaskParams& task) {
  return task.actuation == sim::Actuation::Force ? task.f_max : task.a_max;
}

std::vector<RolloutSample> roll_out_policy(core::Agent& agent, CartPoleTaskParams task, double dt,
                                           double seconds, std::uint64_t seed) {
  if (agent.observation_dim() != task.observation_dim()) {
    throw UsageError("the policy observes " + std::to_string(agent.observation_dim()) +
                     " values, the task gives " + std::to_string(task.observation_dim()));
  }
  if (!(dt > 0.0) || seconds / dt > static_cast<double>(kMaxRolloutSteps)) {
    throw UsageError("a roll-out of " + format_double(seconds) + " s at dt " + format_double(dt) +
                     " s exceeds the limit of " + std::to_string(kMaxRolloutSteps) + " steps");
  }
  task.success_s = seconds;  // the whole requested duration
  task.success_steps = 0;
  task.hold_s = 0.0;  // no success rule (swing-up: its hold may exceed the duration)
  CartPoleTask env(task, dt);
  agent.set_exploration(false);
  const double a_max = action_max(task);
  std::vector<RolloutSample> samples;
  run_epoch(agent, env, seed, 1, [&](const EpochStep& s) {
    RolloutSample f;
    f.t = static_cast<double>(s.step) * dt;
    f.state = s.state;
    f.value = s.value;
    // The end carries no action: the cart coasts in the last frame.
    f.action = s.end ? 0.0 : a_max * std::clamp(s.action[0], -1.0, 1.0);
    samples.push_back(f);
  });
  return samples;
}

EpochRecord evaluate_episode(core::Agent& agent, const CartPoleTaskParams& task, double dt,
                             std::uint64_t seed, int k) {
  if (agent.observation_dim() != task.observation_dim()) {
    throw UsageError("the policy observes " + std::to_string(agent.observation_dim()) +
                     " values, the task gives " + std::to_string(task.observation_dim()));
  }
  CartPoleTask env(task, dt);
  agent.set_exploration(false);
  return run_epoch(agent, env, epoch_seed(seed, k), k);
}

PolicyEvaluation evaluate_policy(core::Agent& agent, const CartPoleTaskParams& task, double dt,
                                 int episodes, std::uint64_t seed,
                                 const std::function<void()>& after_episode) {
  if (episodes < 1 || episodes > kMaxEvaluationEpisodes) {
    throw UsageError("--episodes: must be in 1.." + std::to_string(kMaxEvaluationEpisodes) +
                     ", got " + std::to_string(episodes));
  }
  PolicyEvaluation out;
  out.returns.reserve(static_cast<std::size_t>(episodes));
  out.lengths.reserve(static_cast<std::size_t>(episodes));
  for (int k = 1; k <= episodes; ++k) {
    const EpochRecord rec = evaluate_episode(agent, task, dt, seed, k);
    out.returns.push_back(rec.episode_return);
    out.lengths.push_back(rec.steps);
    if (after_episode) after_episode();
  }
  return out;
}

}  // namespace cac::tasks
