// The actor's parameters: their checks and the per-step constants at a control period.
#include "cac/core/actor_params.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"

namespace cac::core {

void ActorParams::validate(std::string_view prefix) const {
  require_param(hidden_units >= 0, prefix, "hidden_units",
                "must be >= 0, got " + std::to_string(hidden_units));
  require_param(hidden_units <= kMaxHiddenUnits, prefix, "hidden_units",
                std::to_string(hidden_units) + " exceeds the limit of " +
                    std::to_string(kMaxHiddenUnits) + " units");
  require_param(std::isfinite(noise_std) && noise_std >= 0.0, prefix, "noise_std",
                "must be finite and >= 0, got " + format_double(noise_std));
  require_param(std::isfinite(learning_rate) && learning_rate >= 0.0, prefix, "learning_rate",
                "must be finite and >= 0, got " + format_double(learning_rate));
  require_param(std::isfinite(bias_value), prefix, "bias_value", "must be finite");
  require_param(std::isfinite(init_weight_range) && init_weight_range >= 0.0, prefix,
                "init_weight_range",
                "must be finite and >= 0, got " + format_double(init_weight_range));
  // A bound the initial weights already break would be a second, silent initial rule.
  require_param(std::isfinite(weight_bound) && weight_bound >= 0.0, prefix, "weight_bound",
                "must be finite and >= 0 (0 = off), got " + format_double(weight_bound));
  require_param(weight_bound == 0.0 || init_weight_range <= weight_bound, prefix, "weight_bound",
                "must be 0 (off) or >= init_weight_range " + format_double(init_weight_range) +
                    ", got " + format_double(weight_bound));
  require_param(
      std::isfinite(failure_step_scale) && failure_step_scale >= 0.0 && failure_step_scale <= 1.0,
      prefix, "failure_step_scale", "must be in [0, 1], got " + format_double(failure_step_scale));
  if (step_schedule == ActorStepSchedule::Caught) {
    require_param(std::isfinite(catch_return), prefix, "catch_return",
                  "must be finite [reward units], got " + format_double(catch_return));
    require_param(std::isfinite(caught_learning_rate) && caught_learning_rate >= 0.0, prefix,
                  "caught_learning_rate",
                  "must be finite and >= 0, got " + format_double(caught_learning_rate));
  }
  switch (time_rule) {
    case ActorTimeRule::PerStep:
      require_param(
          std::isfinite(noise_correlation) && noise_correlation >= 0.0 && noise_correlation < 1.0,
          prefix, "noise_correlation",
          "must be in [0, 1), got " + format_double(noise_correlation));
      require_param(std::isfinite(trace_decay) && trace_decay >= 0.0 && trace_decay < 1.0, prefix,
                    "trace_decay", "must be in [0, 1), got " + format_double(trace_decay));
      break;
    case ActorTimeRule::Continuous:
      require_param(std::isfinite(tau_a) && tau_a > 0.0, prefix, "tau_a",
                    "must be finite and > 0 [s], got " + format_double(tau_a));
      require_param(std::isfinite(tau_n) && tau_n >= 0.0, prefix, "tau_n",
                    "must be finite and >= 0 [s], got " + format_double(tau_n));
      break;
  }
}

void check_control_period(double dt) {
  if (!std::isfinite(dt) || dt <= 0.0) {
    throw UsageError("dt: control period must be finite and > 0 [s], got " + format_double(dt));
  }
}

ActorParams effective_actor_params(const ActorParams& p, double dt) {
  check_control_period(dt);
  ActorParams e = p;
  if (p.time_rule == ActorTimeRule::Continuous) {
    e.trace_decay = std::exp(-dt / p.tau_a);
    e.noise_correlation = p.tau_n > 0.0 ? std::exp(-dt / p.tau_n) : 0.0;
    e.time_rule = ActorTimeRule::PerStep;
  }
  e.validate("actor.");
  return e;
}

}  // namespace cac::core
