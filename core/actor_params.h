// The actor's parameters (core/actor.h) and how its constants follow the control period: per
// step as given, or in seconds (docs/learner.md §3.1). Light: no Eigen, for configuration code.
#pragma once

#include <array>
#include <string_view>

#include "cac/base/enum_names.h"
#include "cac/core/activation.h"
#include "cac/core/limits.h"

namespace cac::core {

// How the actor's constants follow the control period.
enum class ActorTimeRule {
  PerStep,     // trace_decay and noise_correlation as given, per step
  Continuous,  // from tau_a and tau_n [s]: the same in seconds at every dt
};
constexpr auto enum_names(ActorTimeRule) {
  return std::array{EnumName{ActorTimeRule::PerStep, "per-step"},
                    EnumName{ActorTimeRule::Continuous, "continuous"}};
}
constexpr std::string_view enum_noun(ActorTimeRule) { return "rule"; }

// Whether the actor's step changes once the learner has caught its task (issue 31).
enum class ActorStepSchedule {
  Constant,  // learning_rate throughout
  Caught,    // learning_rate until the first exploring episode whose summed reward reaches
             // catch_return, caught_learning_rate from the next update on (latched)
};
constexpr auto enum_names(ActorStepSchedule) {
  return std::array{EnumName{ActorStepSchedule::Constant, "constant"},
                    EnumName{ActorStepSchedule::Caught, "caught"}};
}
constexpr std::string_view enum_noun(ActorStepSchedule) { return "schedule"; }

// Defaults are the cart-pole prototype's values (spec §5).
struct ActorParams {
  int hidden_units = 0;            // optional hidden layer of noisy units (0 = none)
  double noise_std = 0.05;         // s: sigma_j ~ N(0, s^2) fresh each step [action units]
  double learning_rate = 1.0;      // epsilon_a (1/s^2 folded in); per step at every dt (§3.1)
  bool bias_input = false;         // whether each unit has a constant bias input
  double bias_value = 1.0;         // value of that bias input
  double init_weight_range = 0.0;  // w ~ U(+-range); 0 => w0 = 0
  // B: after each update every weight is clipped to [-B, B], each synapse on its own (a local
  // rule: it reads only its own weight). 0 = off, the unbounded rule bit for bit.
  double weight_bound = 0.0;
  // f: the step at a failure (a terminated episode's last update) is scaled by f, the other
  // steps are not; 1 = the unscaled rule bit for bit (every preset), 0 = no actor step there.
  double failure_step_scale = 1.0;
  // The step schedule: constant (every preset before it) or caught. The catch is a signal of
  // the learner's own, its episode's return G = r(1) + ... + r(T) in the task's reward units
  // (the swing-up's cos-theta reward: cos(theta) dt summed, at most the episode's length in s).
  ActorStepSchedule step_schedule = ActorStepSchedule::Constant;
  double catch_return = 8.0;          // G* [reward units, summed over an episode]
  double caught_learning_rate = 1.0;  // epsilon_a after the catch, as learning_rate [1]
  Activation activation = Activation::Tanh;
  ActorTimeRule time_rule = ActorTimeRule::PerStep;
  // Per-step rule. rho: 0 = white noise (the paper). > 0: Gaussian AR(1) noise (an
  // Ornstein-Uhlenbeck process sampled every step) with stationary std s,
  // sigma(t) = rho sigma(t-1) + sqrt(1-rho^2) s eta(t), drawn stationary at each episode start;
  // the trace then takes the exact score of that process (docs/learner.md §3).
  double trace_decay = 0.95;       // gamma_a per step
  double noise_correlation = 0.0;  // rho per step
  // Continuous rule: gamma_a = exp(-dt/tau_a), rho = exp(-dt/tau_n) (tau_n = 0: white).
  double tau_a = 1.0;  // [s]
  double tau_n = 0.0;  // [s]

  // Throws cac::UsageError naming the first bad field as prefix + name (the keys of the rule
  // in force only).
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("hidden_units", hidden_units, "hidden noisy units of the actor, 0 = none [units]");
    v("noise_std", noise_std,
      "std s of the node-perturbation noise, fresh each step [action units]");
    v("learning_rate", learning_rate, "actor step epsilon_a, 1/s^2 folded in [1]");
    v("bias_input", bias_input, "give each actor unit a constant bias input [bool]");
    v("bias_value", bias_value, "value of the actor's bias input [1]");
    v("init_weight_range", init_weight_range, "initial actor weights ~ U(+-range), 0 => all 0 [1]");
    v("weight_bound", weight_bound,
      "bound B on every actor weight, each clipped to [-B, B] after each update, 0 = off [1]");
    v("failure_step_scale", failure_step_scale,
      "factor f in [0, 1] on the actor's step at a failure (a terminated episode's last "
      "update), 1 = as every other step [1]");
    v.rule("step_schedule", step_schedule,
           "the actor's step: constant (learning_rate throughout) or caught (learning_rate "
           "until the first exploring episode whose summed reward reaches catch_return, then "
           "caught_learning_rate for good)");
    if (step_schedule == ActorStepSchedule::Caught) {
      v("catch_return", catch_return,
        "the catch: an exploring episode's summed reward G >= catch_return [reward units]");
      v("caught_learning_rate", caught_learning_rate,
        "actor step epsilon_a after the catch, 1/s^2 folded in, as learning_rate [1]");
    }
    v("activation", activation, "actor activation: tanh | rational-tanh");
    v.rule("time_rule", time_rule,
           "how the constants follow dt: per-step (trace_decay, noise_correlation as given) or "
           "continuous (from tau_a, tau_n in seconds)");
    if (time_rule == ActorTimeRule::PerStep) {
      v("trace_decay", trace_decay, "actor eligibility-trace decay gamma_a, in [0,1) [per step]");
      v("noise_correlation", noise_correlation,
        "AR(1) correlation rho of the noise per step, in [0,1); 0 = white noise [per step]");
    } else {
      v("tau_a", tau_a, "actor trace time constant, gamma_a = exp(-dt/tau_a) [s]");
      v("tau_n", tau_n, "OU exploration-noise time constant, rho = exp(-dt/tau_n), 0 = white [s]");
    }
  }
};

// The per-step actor at control period dt [s]: as given under the per-step rule; under the
// continuous rule gamma_a and rho from tau_a and tau_n. Validated.
ActorParams effective_actor_params(const ActorParams& p, double dt);

// Throws cac::UsageError "dt: ..." unless dt is finite and > 0 [s].
void check_control_period(double dt);

}  // namespace cac::core
