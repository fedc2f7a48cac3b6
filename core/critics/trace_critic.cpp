// The shared keys of the supervised-trace critics: checks, and the per-step constants at a
// control period (the dt-scaled steps, lambda per step).
#include "cac/core/critics/trace_critic.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"

namespace cac::core {

namespace {

bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

void check_ridge(double ridge, double hidden_step, double readout_step, std::string_view prefix) {
  require_param(ridge * hidden_step < 1.0 && ridge * readout_step < 1.0, prefix, "ridge",
                "ridge * step must be < 1 (the decay factor 1 - eps*lambda must stay positive)");
}

void TraceCriticParams::validate(std::string_view prefix) const {
  require_param(finite_nonneg(ridge), prefix, "ridge",
                "must be finite and >= 0, got " + format_double(ridge));
  require_param(std::isfinite(bias_input), prefix, "bias_input", "must be finite");
  require_param(finite_nonneg(tail_gain_max), prefix, "tail_gain_max",
                "must be finite and >= 0 (0 = unbounded), got " + format_double(tail_gain_max));
  require_param(finite_nonneg(readout_gain_max), prefix, "readout_gain_max",
                "must be finite and >= 0 (0 = off), got " + format_double(readout_gain_max));
  require_param(finite_nonneg(synapse_gain_max), prefix, "synapse_gain_max",
                "must be finite and >= 0 (0 = off), got " + format_double(synapse_gain_max));
  require_param(
      std::isfinite(bootstrap_lambda) && bootstrap_lambda >= 0.0 && bootstrap_lambda <= 1.0, prefix,
      "bootstrap_lambda", "must be in [0, 1], got " + format_double(bootstrap_lambda));
  require_param(std::isfinite(bootstrap_dt_ref) && bootstrap_dt_ref > 0.0, prefix,
                "bootstrap_dt_ref",
                "must be finite and > 0 [s], got " + format_double(bootstrap_dt_ref));
  if (step_rule == StepRule::DtScaled) {
    require_param(finite_nonneg(step_coef), prefix, "step_coef",
                  "must be finite and >= 0, got " + format_double(step_coef));
    require_param(std::isfinite(step_dt_ref) && step_dt_ref > 0.0, prefix, "step_dt_ref",
                  "must be finite and > 0 [s], got " + format_double(step_dt_ref));
    require_param(finite_nonneg(readout_step_ratio), prefix, "readout_step_ratio",
                  "must be finite and >= 0, got " + format_double(readout_step_ratio));
  }
}

TraceRule TraceConstants::rule(const TraceCriticParams& p, double nlms_gain_max,
                               TailRounding rounding) const {
  TraceRule r;
  r.gamma = gamma;
  r.ridge = p.ridge;
  r.terminal_tail = p.terminal_tail;
  r.tail_gain_max = p.tail_gain_max;
  r.nlms_gain_max = nlms_gain_max;
  r.synapse_gain_max = p.synapse_gain_max;
  r.tail_rounding = rounding;
  r.bootstrap_lambda = bootstrap_lambda;
  return r;
}

TraceConstants trace_constants(const TraceCriticParams& p, const CriticSetup& setup,
                               double fixed_hidden, double fixed_readout) {
  TraceConstants c;
  c.gamma = setup.gamma;
  // lambda per bootstrap_dt_ref seconds -> per step, so that tau_lambda is the same at every
  // dt (pow(1, .) = 1 exactly: no bootstrapping stays bit-identical).
  c.bootstrap_lambda = setup.dt > 0.0 ? std::pow(p.bootstrap_lambda, setup.dt / p.bootstrap_dt_ref)
                                      : p.bootstrap_lambda;
  switch (p.step_rule) {
    case StepRule::DtScaled: {
      if (!(setup.dt > 0.0)) {
        throw UsageError(
            "step_rule: dt-scaled needs a control period, and this critic runs without one "
            "(set step_rule=fixed and its steps)");
      }
      const double eps = p.step_coef * (1.0 - c.gamma) * (setup.dt / p.step_dt_ref);
      c.hidden_step = eps;
      c.readout_step = p.readout_step_ratio * eps;
      break;
    }
    case StepRule::Fixed:
      c.hidden_step = fixed_hidden;
      c.readout_step = fixed_readout;
      break;
  }
  c.hidden_step *= setup.step_gain;  // (x * 1.0 == x: no gain changes nothing)
  c.readout_step *= setup.step_gain;
  c.target_scale = p.reward_units ? 1.0 / (1.0 - c.gamma) : 1.0;
  check_ridge(p.ridge, c.hidden_step, c.readout_step, "");
  return c;
}

}  // namespace cac::core
