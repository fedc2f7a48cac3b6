// Agent configuration: validation and the effective critic parameters at a control period.
#include "core/agent_config.h"

#include <cmath>
#include <string>

#include "base/error.h"
#include "base/number.h"

namespace cac::core {

void AgentConfig::validate() const {
  // algo, critic_kind and critic_step_rule are enums: a bad name never gets this far.
  if (!std::isfinite(tau_c) || tau_c <= 0.0) {
    throw UsageError("tau_c: must be finite and > 0 [s], got " + format_double(tau_c));
  }
  if (!std::isfinite(critic_step_coef) || critic_step_coef < 0.0) {
    throw UsageError("critic_step_coef: must be finite and >= 0, got " +
                     format_double(critic_step_coef));
  }
  if (!std::isfinite(critic_step_dt_ref) || critic_step_dt_ref <= 0.0) {
    throw UsageError("critic_step_dt_ref: must be finite and > 0 [s], got " +
                     format_double(critic_step_dt_ref));
  }
  if (!std::isfinite(critic_readout_step_ratio) || critic_readout_step_ratio < 0.0) {
    throw UsageError("critic_readout_step_ratio: must be finite and >= 0, got " +
                     format_double(critic_readout_step_ratio));
  }
  if (!std::isfinite(pg_baseline_rate) || pg_baseline_rate < 0.0 || pg_baseline_rate > 1.0) {
    throw UsageError("pg_baseline_rate: must be in [0, 1], got " + format_double(pg_baseline_rate));
  }
  if (!std::isfinite(tau_a) || tau_a <= 0.0) {
    throw UsageError("tau_a: must be finite and > 0 [s], got " + std::to_string(tau_a));
  }
  if (!std::isfinite(tau_n) || tau_n < 0.0) {
    throw UsageError("tau_n: must be finite and >= 0 [s], got " + std::to_string(tau_n));
  }
  if (!std::isfinite(pg_baseline_rate_per_s) || pg_baseline_rate_per_s < 0.0) {
    throw UsageError("pg_baseline_rate_per_s: must be finite and >= 0 [1/s], got " +
                     std::to_string(pg_baseline_rate_per_s));
  }
  actor.validate("actor.");
  actor_code.validate("actor_code.");
  critic.validate("critic.");
  critic_code.validate("critic_code.");
  signal_mix.validate("signal_mix.");
  asace.validate("asace.");
}

void check_control_period(double dt) {
  if (!std::isfinite(dt) || dt <= 0.0) {
    throw UsageError("dt: control period must be finite and > 0 [s], got " + format_double(dt));
  }
}

CascadeCriticParams effective_critic_params(const AgentConfig& cfg, double dt) {
  check_control_period(dt);
  CascadeCriticParams p = cfg.critic;
  p.gamma = std::exp(-dt / cfg.tau_c);
  // lambda per bootstrap_dt_ref seconds -> per step, so that tau_lambda is the same at every
  // dt (pow(1, .) = 1 exactly: no bootstrapping stays bit-identical).
  p.bootstrap_lambda = std::pow(cfg.critic.bootstrap_lambda, dt / cfg.critic.bootstrap_dt_ref);
  switch (cfg.critic_step_rule) {
    case CriticStepRule::DtScaled: {
      const double eps = cfg.critic_step_coef * (1.0 - p.gamma) * (dt / cfg.critic_step_dt_ref);
      p.hidden_step = eps;
      p.output_step = cfg.critic_readout_step_ratio * eps;
      break;
    }
    case CriticStepRule::Fixed:
      break;
  }
  p.validate("critic.");
  return p;
}

ActorParams effective_actor_params(const AgentConfig& cfg, double dt) {
  check_control_period(dt);
  ActorParams p = cfg.actor;
  switch (cfg.actor_time_rule) {
    case ActorTimeRule::PerStep:
      break;
    case ActorTimeRule::Continuous:
      p.trace_decay = std::exp(-dt / cfg.tau_a);
      p.noise_correlation = cfg.tau_n > 0.0 ? std::exp(-dt / cfg.tau_n) : 0.0;
      break;
  }
  p.validate("actor.");
  return p;
}

double effective_pg_baseline_rate(const AgentConfig& cfg, double dt) {
  check_control_period(dt);
  switch (cfg.actor_time_rule) {
    case ActorTimeRule::PerStep:
      return cfg.pg_baseline_rate;
    case ActorTimeRule::Continuous:
      return -std::expm1(-dt * cfg.pg_baseline_rate_per_s);
  }
  return cfg.pg_baseline_rate;
}

}  // namespace cac::core
