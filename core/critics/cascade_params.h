// The parameters of the neural cascade critic (core/critics/cascade_critic.h), apart from the
// class so that configuration code (the two-cue task's tuned defaults) needs no Eigen.
#pragma once

#include <string_view>

#include "cac/core/activation.h"
#include "cac/core/critics/trace_critic.h"
#include "cac/core/limits.h"

namespace cac::core {

// Defaults are the reference code's two-cue values; the cart-pole's are a preset
// (presets/cac.json).
struct CascadeCriticParams {
  int hidden_units = 7;              // H sibling units
  double hidden_init_range = 0.003;  // hidden weights ~ U(+-range)
  double readout_bias = 1.0;         // value of the constant input of the readout
  double readout_init_first = 1.0;   // initial readout weight on h_1 (all others 0)
  Activation activation = Activation::RationalTanh;
  double hidden_step = 3e-6;  // epsilon of the hidden units [per step], fixed rule
  double output_step = 1e-3;  // epsilon of the readout [per step], fixed rule
  // Lambda per hidden unit (issue 31, candidate (v)): unit k of H (k = 0..H-1) bootstraps with
  // lambda_k = lambda^(ratio^(k/(H-1))), its bootstrap rate -ln(lambda_k) ratio^(k/(H-1)) times
  // the first unit's; the readout keeps lambda. 1 = one lambda for all (bit for bit).
  double bootstrap_unit_ratio = 1.0;
  TraceCriticParams trace;  // the keys every trace critic has

  // Throws cac::UsageError naming the first bad field as prefix + name.
  void validate(std::string_view prefix = "") const;
  // The lambda of hidden unit k for the per-step lambda `lambda` (bootstrap_unit_ratio).
  double unit_lambda(double lambda, int k) const;

  template <class V>
  void visit(V& v) {
    v("hidden_units", hidden_units, "number H of sibling hidden units of the cascade [units]");
    v("hidden_init_range", hidden_init_range, "hidden weights start ~ U(+-range) [1]");
    v("readout_bias", readout_bias, "value of the constant input of the readout [1]");
    v("readout_init_first", readout_init_first, "initial readout weight on h_1, others 0 [1]");
    v("activation", activation, "hidden activation: rational-tanh | tanh");
    trace.visit(v);
    v("bootstrap_unit_ratio", bootstrap_unit_ratio,
      "lambda per cascade unit: unit k's bootstrap rate -ln(lambda) is ratio^(k/(H-1)) times "
      "the first's (lambda_k = bootstrap_lambda^(ratio^(k/(H-1)))); 1 = one lambda [1, > 0]");
    if (trace.step_rule == StepRule::Fixed) {
      v("hidden_step", hidden_step, "step size of the hidden units [per step]");
      v("output_step", output_step, "step size of the linear readout [per step]");
    }
  }
};

}  // namespace cac::core
