// Up-front checks of a trial's settings against the limits of trial_limits.h.
#include "cac/tasks/cartpole/trial_limits.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/core/agent.h"
#include "cac/tasks/cartpole/cartpole_task.h"

namespace cac::tasks {

void check_dt(double dt, std::string_view flag) {
  if (!(std::isfinite(dt) && dt >= kMinDt && dt <= kMaxDt)) {
    throw UsageError(std::string(flag) + ": must be in [" + format_double(kMinDt) + ", " +
                     format_double(kMaxDt) + "] s, got " + format_double(dt));
  }
}

void check_task(const CartPoleTaskParams& task, double dt, std::string_view dt_flag) {
  check_dt(dt, dt_flag);
  task.validate();
  if (task.substeps > kMaxSubsteps) {
    throw UsageError("task.substeps: " + std::to_string(task.substeps) + " exceeds the limit of " +
                     std::to_string(kMaxSubsteps));
  }
  // In double: success_s / dt may not fit a step count.
  const double steps =
      task.success_steps > 0 ? static_cast<double>(task.success_steps) : task.success_s / dt;
  if (steps > static_cast<double>(kMaxEpochSteps)) {
    throw UsageError(std::string(task.success_steps > 0 ? "task.success_steps" : "task.success_s") +
                     ": a successful epoch of " + format_double(std::ceil(steps)) +
                     " steps at dt " + format_double(dt) + " s exceeds the limit of " +
                     std::to_string(kMaxEpochSteps) + " steps");
  }
}

void check_trial(const TrainConfig& cfg, double dt, std::string_view dt_flag) {
  check_task(cfg.task, dt, dt_flag);
  cfg.validate();
  // The agent's dt-derived parameters are checked where they are made; building the agent once
  // (a few small matrices) runs exactly those checks.
  const CartPoleTask task(cfg.task, dt);
  try {
    (void)core::make_agent(cfg.agent, dt, task.observation_dim(), CartPoleTask::action_dim(), 0);
  } catch (const UsageError& e) {
    throw UsageError(std::string(kAgentKey) + "." + e.what() + " (derived from dt " +
                     format_double(dt) + " s)");
  }
}

}  // namespace cac::tasks
