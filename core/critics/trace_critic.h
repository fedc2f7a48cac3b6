// What the critics built of supervised-trace units (core/supervised_trace.h: cascade, linear)
// share: the rule's constants, bootstrapping, and how their step sizes follow the control
// period. Each such critic holds one TraceCriticParams and lists it in its visit(); the keys
// keep their names across those critics, so switching between them keeps their values.
#pragma once

#include <array>
#include <string_view>

#include "cac/base/enum_names.h"
#include "cac/core/critic.h"
#include "cac/core/supervised_trace.h"

namespace cac::core {

// How a trace critic's step sizes are set.
enum class StepRule {
  DtScaled,  // eps = step_coef * (1 - gamma) * (dt / step_dt_ref); needs a control period
  Fixed,     // the critic's own step keys as given, per step
};
constexpr auto enum_names(StepRule) {
  return std::array{EnumName{StepRule::DtScaled, "dt-scaled"}, EnumName{StepRule::Fixed, "fixed"}};
}
constexpr std::string_view enum_noun(StepRule) { return "rule"; }

struct TraceCriticParams {
  double ridge = 0.0;         // lambda: theta <- (1 - eps*lambda) theta each step
  double bias_input = 1e-4;   // value of the constant input appended to x
  bool reward_units = false;  // train toward r/(1-gamma): V in reward units
  bool terminal_tail = true;  // apply the absorbing zero-reward tail at terminal steps
  // Bound on the gain of the terminal tail (docs/critic-study.md). 0 = unbounded: the
  // first-order tail theta -= eps*gamma/(1-gamma)*e1 (the reference behaviour). > 0: each
  // unit's tail is scaled by min(1, tail_gain_max / g), g = eps*gamma/(1-gamma)*P, where
  // P = sum_i gamma^(T-i) |dy_i/dtheta|^2 is the unit's trace-weighted input power. g bounds
  // the tail's gain on the predictions in the trace, so with tail_gain_max <= 1 the tail never
  // overshoots (never flips the sign of) them, and with <= 2 it is a contraction.
  double tail_gain_max = 0.0;
  // NLMS-like normalization of the readout (docs/critic-study.md). 0 = off (the reference
  // behaviour). > 0: the sample of step t enters the readout's traces with weight
  // 1 / (1 + eps_o P(t) / ((1-gamma) readout_gain_max)), P(t) its trace-weighted input power,
  // so its in-flight gain kappa = eps_o P / (1-gamma) becomes kappa / (1 + kappa /
  // readout_gain_max) < readout_gain_max. It depends on the past only: same fixed point.
  double readout_gain_max = 0.0;
  // Per-synapse NLMS of every unit (issue 31, candidate (ii); docs/learner.md §2). 0 = off.
  // > 0: synapse i's samples enter its traces weighted by 1 / (1 + eps P_i / ((1-gamma)
  // synapse_gain_max)), P_i its own trace-weighted input power: each synapse's in-flight gain
  // eps P_i / (1-gamma) stays below synapse_gain_max.
  double synapse_gain_max = 0.0;
  // Bootstrapping of every unit's target (docs/learner.md §1.1). bootstrap_lambda in [0, 1]:
  // 1 = the Monte-Carlo-like rule of §1 (the reference behaviour, bit for bit); < 1: each
  // target mixes the reward with the discounted next prediction, the TD(lambda) fixed point.
  // With a clock (agents) lambda is given per bootstrap_dt_ref seconds and used as
  // lambda^(dt/bootstrap_dt_ref) per step, a bootstrap time constant
  // tau_lambda = -bootstrap_dt_ref/ln(lambda) at every dt; without one, per step.
  double bootstrap_lambda = 1.0;
  double bootstrap_dt_ref = 0.02;  // [s]
  // Per step by itself (a critic knows no clock); the cac algorithm chooses dt-scaled for its
  // default critic (core/algos/cac.h).
  StepRule step_rule = StepRule::Fixed;
  // Dt-scaled rule (spec §5's 1e-2 (1-gamma_c) (dt/0.01)): eps for the hidden units, and
  // readout_step_ratio * eps for the readout (and the linear critic's one unit).
  double step_coef = 1e-2;          // [1]
  double step_dt_ref = 0.01;        // [s] control period at which the coefficient was tuned
  double readout_step_ratio = 1.0;  // [1]

  // Throws cac::UsageError naming the first bad field as prefix + name.
  void validate(std::string_view prefix) const;

  template <class V>
  void visit(V& v) {
    v("ridge", ridge, "ridge (weight decay) coefficient lambda, theta *= 1-eps*lambda [1]");
    v("bias_input", bias_input, "value of the constant input appended to the observation [1]");
    v("reward_units", reward_units, "train toward r/(1-gamma) so V is in reward units [bool]");
    v("terminal_tail", terminal_tail,
      "at a terminal step apply the zero-reward tail theta -= eps*gamma/(1-gamma)*e1 [bool]");
    v("tail_gain_max", tail_gain_max,
      "bound on the terminal tail's gain eps*gamma/(1-gamma)*P per unit (P: trace-weighted "
      "input power); 0 = unbounded first-order tail, 1 = never overshoots [1]");
    v("readout_gain_max", readout_gain_max,
      "NLMS normalization of the readout: bound on its in-flight gain eps_o*P/(1-gamma); "
      "0 = off [1]");
    v("synapse_gain_max", synapse_gain_max,
      "per-synapse NLMS of every unit: bound on each synapse's in-flight gain "
      "eps*P_i/(1-gamma) (P_i: its trace-weighted input power); 0 = off [1]");
    v("bootstrap_lambda", bootstrap_lambda,
      "bootstrapped target: lambda in [0,1], 1 = Monte-Carlo-like (no bootstrapping); agents: "
      "per bootstrap_dt_ref seconds, lambda^(dt/bootstrap_dt_ref) per step [1]");
    v("bootstrap_dt_ref", bootstrap_dt_ref,
      "agents: the control period at which bootstrap_lambda is given [s]");
    v.rule("step_rule", step_rule,
           "how the step sizes follow dt: dt-scaled (eps = step_coef*(1-gamma)*dt/step_dt_ref) "
           "or fixed (the critic's step keys as given)");
    if (step_rule == StepRule::DtScaled) {
      v("step_coef", step_coef, "coefficient of the dt-scaled step rule [1]");
      v("step_dt_ref", step_dt_ref, "reference control period of the dt-scaled rule [s]");
      v("readout_step_ratio", readout_step_ratio,
        "readout (and linear critic) step = ratio * hidden step (1 = equal) [1]");
    }
  }
};

// The per-step constants of a trace critic at its setup.
struct TraceConstants {
  double gamma = 0.98;
  double bootstrap_lambda = 1.0;  // per step
  double hidden_step = 0.0;       // eps of the hidden units [per step]
  double readout_step = 0.0;      // eps of the readout, or of the one unit [per step]
  double target_scale = 1.0;      // 1/(1-gamma) in reward units, else 1

  // The supervised-trace rule of these constants with an NLMS bound and a tail rounding (only
  // readouts are NLMS-weighted).
  TraceRule rule(const TraceCriticParams& p, double nlms_gain_max, TailRounding rounding) const;
};

// The constants of `p` at `setup`; fixed_hidden and fixed_readout are the critic's own step
// keys (used under the fixed rule). Throws UsageError "step_rule: ..." for the dt-scaled rule
// without a clock, "ridge: ..." when ridge * step >= 1.
TraceConstants trace_constants(const TraceCriticParams& p, const CriticSetup& setup,
                               double fixed_hidden, double fixed_readout);

// Throws UsageError "<prefix>ridge: ..." unless ridge * step < 1 for both steps.
void check_ridge(double ridge, double hidden_step, double readout_step, std::string_view prefix);

}  // namespace cac::core
