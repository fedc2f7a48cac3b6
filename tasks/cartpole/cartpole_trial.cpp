// The trial protocol: epochs of one agent on the cart-pole until successes_to_win consecutive
// successes (paper: three) or max_failures failures,
// with divergence detection. The named presets live in cartpole_presets.cpp.
#include "cac/tasks/cartpole/cartpole_trial.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <span>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/rng.h"

namespace cac::tasks {

namespace {

// Seed tags: a trial's agent and epochs draw from disjoint, named streams of its seed.
const std::uint64_t kAgentTag = hash_tag("cartpole.agent");
const std::uint64_t kEpochTag = hash_tag("cartpole.epoch");

// A value estimate this many times larger than the largest reward magnitude is taken as a
// diverged critic. A converged critic stays within max|r| / (1 - gamma_c) (about 50 |r| at
// tau_c = 0.5 s, dt = 0.01 s); a runaway readout grows geometrically and would otherwise go on
// for hundreds of epochs, learning nothing, before it overflows into NaN.
constexpr double kValueDivergenceFactor = 1e9;

[[noreturn]] void diverged(int epoch, long long step, const std::string& what) {
  throw RuntimeFailure("learner diverged at epoch " + std::to_string(epoch) + ", step " +
                       std::to_string(step) + ": " + what);
}

// The observer's view of the current step; an empty action marks the epoch's end.
EpochStep step_view(const core::Agent& agent, const CartPoleTask& task, std::span<const double> obs,
                    std::span<const double> action, double reward) {
  EpochStep v;
  v.step = task.steps();
  v.state = task.state();
  v.observation = obs;
  v.action = action;
  v.reward = reward;
  v.value = agent.value();
  v.intrinsic_reward = agent.intrinsic_reward();
  v.end = action.empty();
  return v;
}

}  // namespace

void TrainConfig::validate() const {
  task.validate();
  agent.validate(std::string(kAgentKey) + ".");
}

std::uint64_t agent_seed(std::uint64_t trial_seed) { return derive_seed(trial_seed, {kAgentTag}); }

std::uint64_t epoch_seed(std::uint64_t trial_seed, int epoch) {
  return derive_seed(trial_seed, {kEpochTag, static_cast<std::uint64_t>(epoch)});
}

EpochRecord run_epoch(core::Agent& agent, CartPoleTask& task, std::uint64_t seed, int epoch,
                      const StepObserver& observe) {
  std::array<double, CartPoleTask::action_dim()> action{};
  const double value_bound =
      kValueDivergenceFactor *
      std::max({1.0, std::abs(task.params().reward_fail), std::abs(task.params().reward_step)});
  std::span<const double> obs = task.reset(seed);
  double reward = 0.0;  // nothing has been done yet: the first step carries no consequence
  double episode_return = 0.0;
  agent.begin_episode();
  while (true) {
    agent.act(obs, reward, action);
    if (!std::isfinite(action[0])) diverged(epoch, task.steps() + 1, "non-finite action");
    if (!(std::abs(agent.value()) <= value_bound)) {
      diverged(epoch, task.steps() + 1,
               "value estimate " + format_double(agent.value()) + " beyond any possible return");
    }
    if (observe) observe(step_view(agent, task, obs, action, reward));
    StepResult r;
    try {
      r = task.step(action);
    } catch (const RuntimeFailure& e) {
      diverged(epoch, task.steps() + 1, e.what());
    }
    episode_return += r.reward;
    if (r.terminated || r.truncated) {
      agent.end_episode(r.observation, r.reward,
                        r.terminated ? core::EpisodeEnd::Terminated : core::EpisodeEnd::Truncated);
      if (!agent.finite()) diverged(epoch, task.steps(), "non-finite learner weights");
      if (observe) observe(step_view(agent, task, r.observation, {}, r.reward));
      return EpochRecord{epoch,     task.steps(),   task.balanced_s(),
                         r.success, episode_return, r.failure};
    }
    obs = r.observation;
    reward = r.reward;
  }
}

TrialResult run_trial_with(std::unique_ptr<core::Agent> agent, CartPoleTask& task,
                           std::uint64_t seed, int max_epochs,
                           const std::function<void(const EpochRecord&)>& on_epoch) {
  if (max_epochs < 1)
    throw UsageError("max_epochs must be >= 1, got " + std::to_string(max_epochs));
  const auto t0 = std::chrono::steady_clock::now();
  TrialResult out;
  const int to_win = task.params().successes_to_win;
  const int max_failures = task.params().max_failures;  // 0: no limit
  int streak = 0;
  int failures = 0;
  for (int epoch = 1; epoch <= max_epochs; ++epoch) {
    const EpochRecord rec = run_epoch(*agent, task, epoch_seed(seed, epoch), epoch);
    out.log.push_back(rec);
    out.epochs = epoch;
    out.steps += rec.steps;
    if (on_epoch) on_epoch(rec);
    streak = rec.success ? streak + 1 : 0;
    failures += rec.success ? 0 : 1;
    if (streak == to_win) {
      out.outcome = TrialOutcome::Success;
      out.epochs_to_success = epoch;
      break;
    }
    if (max_failures > 0 && failures >= max_failures) break;  // rejected: stuck
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.agent = std::move(agent);
  return out;
}

TrialResult run_trial(const TrainConfig& cfg, double dt, std::uint64_t seed, int max_epochs,
                      const std::function<void(const EpochRecord&)>& on_epoch) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw UsageError("dt must be finite and > 0, got " + format_double(dt));
  }
  cfg.validate();
  CartPoleTask task(cfg.task, dt);
  auto agent = core::make_agent(cfg.agent, dt, task.observation_dim(), CartPoleTask::action_dim(),
                                agent_seed(seed));
  return run_trial_with(std::move(agent), task, seed, max_epochs, on_epoch);
}

}  // namespace cac::tasks
