// The bounds of what a cart-pole trial accepts, checked before any work starts or any file is
// written: a value past them would run for hours without a word or exhaust memory, so it is
// refused with the limit in the message (docs/robustness.md lists them).
#pragma once

#include <string_view>

#include "cac/core/limits.h"
#include "cac/tasks/cartpole/cartpole_trial.h"

namespace cac::tasks {

// Control periods a trial accepts [s]. Below kMinDt one epoch takes over a million steps of a
// balanced pole (success_s / dt); above kMaxDt the per-step discount exp(-dt / tau_c) of the
// critic underflows for any sensible tau_c.
inline constexpr double kMinDt = 1e-5;
inline constexpr double kMaxDt = 1.0;
// Physics steps per control step (task.substeps).
inline constexpr int kMaxSubsteps = 1000;
// Control steps one successful epoch takes (success_s / dt, or task.success_steps).
inline constexpr long long kMaxEpochSteps = 10'000'000;
// Hidden units of the actor and of the cascade critic (checked where they are validated).
inline constexpr int kMaxHiddenUnits = core::kMaxHiddenUnits;

// Throws UsageError "FLAG: must be in [1e-05, 1] s, got V" unless dt is in [kMinDt, kMaxDt].
void check_dt(double dt, std::string_view flag);

// Everything a task at `dt` would refuse, thrown now: dt's range (naming `dt_flag`), the task's
// own checks, its substeps and the steps of a successful epoch against the limits above. What
// an environment of the Python module checks (the CLI's ranges there too).
void check_task(const CartPoleTaskParams& task, double dt, std::string_view dt_flag);

// Everything a trial of `cfg` at `dt` would refuse, thrown now: check_task, the configuration
// (with the learner's own limits), the limits above, and the parameters the agent derives from
// dt (its critic's discount). Throws UsageError naming the flag or key.
void check_trial(const TrainConfig& cfg, double dt, std::string_view dt_flag);

}  // namespace cac::tasks
