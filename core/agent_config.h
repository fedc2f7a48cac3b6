// The agent's configuration: which algorithm, which critic and how its step sizes follow the
// control period, with the actor's and the critic's parameters (every key reachable by --set).
#pragma once

#include <array>
#include <string_view>

#include "base/enum_names.h"
#include "core/actor.h"
#include "core/actor_code.h"
#include "core/ase_ace_params.h"
#include "core/cascade_critic.h"
#include "core/coded_critic.h"
#include "core/critic.h"
#include "core/signal_mix_params.h"

namespace cac::core {

// What drives the actor (one actor-critic agent, core/actor_critic_agent.h).
enum class Algo {
  Cac,    // actor-critic: r_int from the critic of critic_kind
  Pg,     // direct policy gradient: r_int = r - b, b an EWMA baseline of the reward
  Asace,  // Barto, Sutton & Anderson (1983): ASE actor, ACE critic (core/ase_ace_agent.h)
};
constexpr auto enum_names(Algo) {
  return std::array{EnumName{Algo::Cac, "cac"}, EnumName{Algo::Pg, "pg"},
                    EnumName{Algo::Asace, "asace"}};
}
constexpr std::string_view enum_noun(Algo) { return "algorithm"; }

// How the critic's step sizes are set (see AgentConfig::critic_step_coef).
enum class CriticStepRule {
  DtScaled,  // eps = critic_step_coef * (1 - gamma_c) * (dt / critic_step_dt_ref)
  Fixed,     // critic.hidden_step / critic.output_step as given
};
constexpr auto enum_names(CriticStepRule) {
  return std::array{EnumName{CriticStepRule::DtScaled, "dt-scaled"},
                    EnumName{CriticStepRule::Fixed, "fixed"}};
}
constexpr std::string_view enum_noun(CriticStepRule) { return "rule"; }

// How the actor's constants follow the control period (see effective_actor_params).
enum class ActorTimeRule {
  PerStep,     // actor.trace_decay, actor.noise_correlation and pg_baseline_rate as given
  Continuous,  // from tau_a, tau_n [s] and pg_baseline_rate_per_s [1/s]; docs/learner.md §3.1
};
constexpr auto enum_names(ActorTimeRule) {
  return std::array{EnumName{ActorTimeRule::PerStep, "per-step"},
                    EnumName{ActorTimeRule::Continuous, "continuous"}};
}
constexpr std::string_view enum_noun(ActorTimeRule) { return "rule"; }

struct AgentConfig {
  Algo algo = Algo::Cac;
  CriticKind critic_kind = CriticKind::Cascade;  // of the cac agent; none: V == 0
  double tau_c = 0.5;  // [s] critic trace time constant: gamma_c = exp(-dt/tau_c)
  // How the critic's step sizes are set: "dt-scaled" uses, for hidden and output alike,
  //   eps = critic_step_coef * (1 - gamma_c) * (dt / critic_step_dt_ref)
  // (spec §5's 1e-2 (1-gamma_c) (dt/0.01)); "fixed" uses critic.hidden_step/output_step as given.
  CriticStepRule critic_step_rule = CriticStepRule::DtScaled;
  double critic_step_coef = 1e-2;    // [1] coefficient of the dt-scaled rule
  double critic_step_dt_ref = 0.01;  // [s] control period at which the coefficient was tuned
  // Under the dt-scaled rule the readout (and the linear critic) gets
  // critic_readout_step_ratio * eps, the hidden units eps. 1 = the same step for both.
  double critic_readout_step_ratio = 1.0;
  double pg_baseline_rate = 1e-3;  // beta per step of the PG EWMA baseline; 0 = no baseline
  // The continuous-time parametrization of the actor (actor_time_rule = continuous): constants
  // that mean the same in seconds at every dt. gamma_a = exp(-dt/tau_a); the noise is an
  // Ornstein-Uhlenbeck process of time constant tau_n and stationary std actor.noise_std
  // (rho = exp(-dt/tau_n), tau_n = 0: white); the PG baseline's beta = 1 - exp(-dt*rate);
  // actor.learning_rate is used as given at every dt, which keeps the expected weight change
  // per second of experience independent of dt (derivation: docs/learner.md §3.1).
  ActorTimeRule actor_time_rule = ActorTimeRule::PerStep;
  double tau_a = 1.0;                   // [s] actor trace time constant
  double tau_n = 0.0;                   // [s] exploration-noise time constant, 0 = white
  double pg_baseline_rate_per_s = 0.1;  // [1/s] PG baseline rate, 0 = no baseline
  ActorParams actor;
  // A fixed local code of the observation that the actor reads instead of the observation
  // (the critic still reads the observation); kind none = the paper. docs/learner.md §3.2.
  ActorCodeParams actor_code;
  // gamma ignored (derived from tau_c), bootstrap_lambda read per bootstrap_dt_ref seconds
  // (effective_critic_params); the task's presets set the rest (e.g. the cart-pole's).
  CascadeCriticParams critic;
  CodedCriticParams critic_code;  // critic_kind = coded only: the critic's own input code
  SignalMixParams signal_mix;     // algo = cac: r - b and a slow critic mixed into r_int
  AseAceParams asace;             // of the asace agent only

  // Throws cac::UsageError naming the first bad key ("actor.noise_std", "tau_c", ...).
  void validate() const;

  template <class V>
  void visit(V& v) {
    v("algo", algo,
      "learning algorithm: cac (actor-critic) | pg (direct policy gradient) | asace (ASE/ACE, "
      "1983)");
    v("critic_kind", critic_kind,
      "critic of the cac agent: cascade | linear | none (V = 0) | coded (critic_code.*)");
    v("tau_c", tau_c, "critic trace time constant, gamma_c = exp(-dt/tau_c) [s]");
    v("critic_step_rule", critic_step_rule,
      "dt-scaled: critic steps = critic_step_coef*(1-gamma_c)*dt/critic_step_dt_ref; "
      "fixed: critic.hidden_step/output_step");
    v("critic_step_coef", critic_step_coef, "coefficient of the dt-scaled critic step rule [1]");
    v("critic_step_dt_ref", critic_step_dt_ref,
      "reference control period of the dt-scaled rule [s]");
    v("critic_readout_step_ratio", critic_readout_step_ratio,
      "dt-scaled rule: readout step = ratio * hidden step (1 = equal) [1]");
    v("pg_baseline_rate", pg_baseline_rate,
      "pg: rate beta of the EWMA reward baseline, 0 = no baseline [per step]");
    v("actor_time_rule", actor_time_rule,
      "per-step: actor.trace_decay/noise_correlation, pg_baseline_rate as given; continuous: "
      "from tau_a, tau_n, pg_baseline_rate_per_s");
    v("tau_a", tau_a, "continuous rule: actor trace time constant, gamma_a = exp(-dt/tau_a) [s]");
    v("tau_n", tau_n,
      "continuous rule: OU exploration-noise time constant, rho = exp(-dt/tau_n), 0 = white [s]");
    v("pg_baseline_rate_per_s", pg_baseline_rate_per_s,
      "continuous rule: PG baseline rate, beta = 1 - exp(-dt*rate), 0 = no baseline [1/s]");
    v.nested("actor", actor);
    v.nested("actor_code", actor_code);
    v.nested("critic", critic);
    v.nested("critic_code", critic_code);
    v.nested("signal_mix", signal_mix);
    v.nested("asace", asace);
  }
};

// The critic parameters an agent actually uses at control period dt [s]: gamma = exp(-dt/tau_c)
// and, under the dt-scaled rule, both step sizes from it. Validates the result.
CascadeCriticParams effective_critic_params(const AgentConfig& cfg, double dt);

// The actor parameters an agent actually uses at control period dt [s]: as given under the
// per-step rule; under the continuous rule gamma_a and rho from tau_a and tau_n. Validates.
ActorParams effective_actor_params(const AgentConfig& cfg, double dt);
// The PG baseline's beta per step at dt [s]: pg_baseline_rate, or from pg_baseline_rate_per_s.
double effective_pg_baseline_rate(const AgentConfig& cfg, double dt);

// Throws cac::UsageError "dt: ..." unless dt is finite and > 0 [s].
void check_control_period(double dt);

}  // namespace cac::core
