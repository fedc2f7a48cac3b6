// The paper's trial protocol on the cart-pole (§IV-A): one fresh agent trained over successive
// epochs until three consecutive successes, or rejected after max_epochs. Shared by `cac train`
// and `cac sweep`; named algorithm presets carry the tuned defaults.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cac/core/agent.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/trial_outcome.h"

namespace cac::tasks {

// The names of a trial's two parameter trees in its keys ("task.a_max", "agent.tau_c").
inline constexpr std::string_view kTaskKey = "task";
inline constexpr std::string_view kAgentKey = "agent";

// Everything a trial needs besides dt, seed and max_epochs. Keys "task.<field>" and
// "agent.<field>" for config files and --set.
struct TrainConfig {
  CartPoleTaskParams task;
  core::AgentConfig agent;

  // Throws UsageError naming the first bad field (task, agent, and their coupling: the
  // agent's observation size comes from the task).
  void validate() const;

  template <class V>
  void visit(V& v) {
    v.nested(kTaskKey, task);
    v.nested(kAgentKey, agent);
  }
};

// Consecutive successful epochs that make a successful trial (paper: three); the default of
// CartPoleTaskParams::successes_to_win.
inline constexpr int kSuccessesToWin = 3;
// Epochs after which a trial is rejected as stuck (paper: 40,000).
inline constexpr int kDefaultMaxEpochs = 40000;

struct EpochRecord {
  int epoch = 0;                // 1-based
  long long steps = 0;          // control steps in this epoch
  double balanced_s = 0;        // time balanced in this epoch [s] (steps * dt)
  bool success = false;         // the task's success (balanced for more than success_s; with hold_s
                                // > 0 also held upright over the last hold_s)
  double episode_return = 0.0;  // the summed reward of the epoch (r(1) .. r(T))
  EpochFailure failure = EpochFailure::None;  // the limit a failed epoch crossed (none if it
                                              // timed out, successful or not)
};

struct TrialResult {
  TrialOutcome outcome = TrialOutcome::Stuck;  // success or stuck (divergence throws)
  std::optional<int> epochs_to_success;  // epochs including the successful ones; none if rejected
  int epochs = 0;                        // epochs run
  long long steps = 0;                   // control steps over all epochs
  double wall_s = 0.0;                   // wall-clock time of the trial [s]
  std::vector<EpochRecord> log;          // one record per epoch
  std::unique_ptr<core::Agent> agent;    // the trained agent
  bool success() const { return outcome == TrialOutcome::Success; }
};

// Seeds of a trial's parts, all derived from the trial seed alone.
std::uint64_t agent_seed(std::uint64_t trial_seed);
std::uint64_t epoch_seed(std::uint64_t trial_seed, int epoch);

// What run_epoch shows an observer: every control step after the agent acted and before the
// physics moves, then once more at the epoch's end (end = true), after the agent saw the end.
struct EpochStep {
  long long step = 0;                   // control steps done before this one (0 at the start)
  sim::CartPoleState state;             // the state the observation was made of
  std::span<const double> observation;  // what the agent saw (noise included)
  std::span<const double> action;       // its output, before the task clamps it; empty at the end
  double reward = 0.0;                  // the reward that came with the observation
  double value = 0.0;                   // agent.value() after acting (after end_episode at the end)
  double intrinsic_reward = 0.0;        // agent.intrinsic_reward(), likewise
  bool end = false;                     // the epoch's last call: no action follows
};
using StepObserver = std::function<void(const EpochStep&)>;

// Runs one epoch of `agent` on `task` from the start drawn by `seed`, learning as the agent
// does (call agent.set_exploration(false) first for a greedy replay). `observe` (optional) sees
// every step (see EpochStep). Throws RuntimeFailure "learner diverged at epoch E, step S: ..."
// if the agent's action, its value or the state stops being finite.
EpochRecord run_epoch(core::Agent& agent, CartPoleTask& task, std::uint64_t seed, int epoch,
                      const StepObserver& observe = {});

// Trains a fresh agent from cfg over successive epochs until task.successes_to_win consecutive
// successes, task.max_failures failures (if > 0) or max_epochs. Everything random derives from
// `seed`. `on_epoch` (optional) sees every epoch as it ends. Throws UsageError for bad arguments,
// RuntimeFailure "diverged at epoch E, step S" if the learner or the physics stops being finite.
TrialResult run_trial(const TrainConfig& cfg, double dt, std::uint64_t seed, int max_epochs,
                      const std::function<void(const EpochRecord&)>& on_epoch = {});

// The protocol loop for an agent built elsewhere (tests drive it with scripted agents).
TrialResult run_trial_with(std::unique_ptr<core::Agent> agent, CartPoleTask& task,
                           std::uint64_t seed, int max_epochs,
                           const std::function<void(const EpochRecord&)>& on_epoch = {});

}  // namespace cac::tasks
