// The neural cascade critic (paper §III-A/B): H sibling nonlinear units on the inputs, each
// trained by supervised eligibility traces toward the residual the units before it leave,
// and a linear readout over [h_1..h_H, 1] trained toward the reward. Every update is local.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "base/rng.h"
#include "core/activation.h"
#include "core/critic.h"
#include "core/json_eigen.h"
#include "core/supervised_trace.h"

namespace cac::core {

// Defaults are the reference code's two-cue values; the cart-pole agent overrides some of them
// (see AgentConfig and docs/learner.md).
struct CascadeCriticParams {
  int hidden_units = 7;              // H sibling units
  double gamma = 0.98;               // per-step discount of the supervised traces [1/step]
  double hidden_step = 3e-6;         // epsilon of the hidden units [per step]
  double output_step = 1e-3;         // epsilon of the readout (and of the linear critic)
  double ridge = 0.0;                // lambda: theta <- (1 - eps*lambda) theta each step
  double hidden_init_range = 0.003;  // hidden weights ~ U(+-range)
  double bias_input = 1e-4;          // value of the constant input appended to x
  double readout_bias = 1.0;         // value of the constant input of the readout
  double readout_init_first = 1.0;   // initial readout weight on h_1 (all others 0)
  Activation activation = Activation::RationalTanh;
  bool reward_units = false;  // train toward r/(1-gamma): V in reward units
  bool terminal_tail = true;  // apply the absorbing zero-reward tail at terminal steps
  // Bound on the gain of the terminal tail (docs/critic-study.md). 0 = unbounded: the
  // first-order tail theta -= eps*gamma/(1-gamma)*e1 (the reference behaviour). > 0: each
  // unit's tail is scaled by min(1, tail_gain_max / g), g = eps*gamma/(1-gamma)*P, where
  // P = sum_i gamma^(T-i) |dy_i/dtheta|^2 is the unit's trace-weighted input power (one scalar
  // trace per unit). g bounds the tail's gain on the predictions in the trace, so with
  // tail_gain_max <= 1 the tail never overshoots (never flips the sign of) them, and with
  // <= 2 it is a contraction, for any step size.
  double tail_gain_max = 0.0;
  // NLMS-like normalization of the readout (docs/critic-study.md). 0 = off (the reference
  // behaviour). > 0: the sample of step t enters the readout's traces with weight
  // 1 / (1 + eps_o P(t) / ((1-gamma) readout_gain_max)), P(t) = sum_{i<=t} gamma^(t-i)
  // |[h(i), b]|^2 its trace-weighted input power. The readout's in-flight gain
  // kappa = eps_o P / (1-gamma) (how far the pending updates of one trace window move V,
  // relative to its error) becomes kappa / (1 + kappa / readout_gain_max) < readout_gain_max.
  // A per-sample weight that depends on the past only: same fixed point.
  double readout_gain_max = 0.0;
  // Per-synapse NLMS of every unit (issue 31, candidate (ii); docs/learner.md §2). 0 = off.
  // > 0: synapse i's samples enter its traces weighted by 1 / (1 + eps P_i / ((1-gamma)
  // synapse_gain_max)), P_i = sum_j beta^(t-j) (dy(j)/dtheta_i)^2 its own trace-weighted input
  // power: each synapse's in-flight gain eps P_i / (1-gamma) stays below synapse_gain_max, so a
  // large step is safe where inputs are dense and kept where they are rare.
  double synapse_gain_max = 0.0;
  // Bootstrapping of every unit's target (docs/learner.md §1.1), one group: bootstrap_*.
  // bootstrap_lambda in [0, 1]: 1 = the Monte-Carlo-like rule of §1 (the reference
  // behaviour, bit for bit); < 1: each target mixes the reward with the discounted next
  // prediction (the readout's V for the cascade, the unit's own output for the linear critic),
  // the TD(lambda) fixed point. A critic used on its own takes it per step; agents read it as
  // lambda per bootstrap_dt_ref seconds and use lambda^(dt/bootstrap_dt_ref) per step, i.e. a
  // bootstrap time constant tau_lambda = -bootstrap_dt_ref/ln(lambda) at every dt.
  double bootstrap_lambda = 1.0;
  double bootstrap_dt_ref = 0.02;  // [s] the control period at which agents read the lambda
  // Lambda per hidden unit (issue 31, candidate (v)): unit k of H (k = 0..H-1) bootstraps with
  // lambda_k = bootstrap_lambda^(ratio^(k/(H-1))), its bootstrap rate -ln(lambda_k) (1/tau_lambda)
  // ratio^(k/(H-1)) times the first unit's; the readout keeps bootstrap_lambda. 1 = one lambda
  // for all (the default, bit for bit). Per step or per bootstrap_dt_ref alike: the power
  // commutes with lambda^(dt/bootstrap_dt_ref).
  double bootstrap_unit_ratio = 1.0;

  // Throws cac::UsageError naming the first bad field as prefix + name.
  void validate(std::string_view prefix = "") const;
  // The supervised-trace rule of these params: gamma, ridge and the tail; NLMS bound and
  // tail rounding as given (only readouts are NLMS-weighted).
  TraceRule trace_rule(double nlms_gain_max, TailRounding rounding) const;
  // bootstrap_lambda of hidden unit k of hidden_units (bootstrap_unit_ratio), per step as given.
  double unit_lambda(int k) const;

  template <class V>
  void visit(V& v) {
    v("hidden_units", hidden_units, "number H of sibling hidden units of the cascade [units]");
    v("gamma", gamma, "per-step discount of the supervised traces, in (0,1) [1]");
    v("hidden_step", hidden_step, "step size of the hidden units [per step]");
    v("output_step", output_step, "step size of the linear readout / linear critic [per step]");
    v("ridge", ridge, "ridge (weight decay) coefficient lambda, theta *= 1-eps*lambda [1]");
    v("hidden_init_range", hidden_init_range, "hidden weights start ~ U(+-range) [1]");
    v("bias_input", bias_input, "value of the constant input appended to the observation [1]");
    v("readout_bias", readout_bias, "value of the constant input of the readout [1]");
    v("readout_init_first", readout_init_first, "initial readout weight on h_1, others 0 [1]");
    v("activation", activation, "hidden activation: rational-tanh | tanh");
    v("reward_units", reward_units, "train toward r/(1-gamma) so V is in reward units [bool]");
    v("terminal_tail", terminal_tail,
      "at a terminal step apply the zero-reward tail theta -= eps*gamma/(1-gamma)*e1 [bool]");
    v("tail_gain_max", tail_gain_max,
      "bound on the terminal tail's gain eps*gamma/(1-gamma)*P per unit (P: trace-weighted "
      "input power); 0 = unbounded first-order tail, 1 = never overshoots [1]");
    v("readout_gain_max", readout_gain_max,
      "NLMS normalization of the readout: bound on its in-flight gain eps_o*P/(1-gamma); "
      "0 = off [1]");
    v("bootstrap_lambda", bootstrap_lambda,
      "bootstrapped target: lambda in [0,1], 1 = Monte-Carlo-like (no bootstrapping); agents: "
      "per bootstrap_dt_ref seconds, lambda^(dt/bootstrap_dt_ref) per step [1]");
    v("bootstrap_dt_ref", bootstrap_dt_ref,
      "agents: the control period at which bootstrap_lambda is given [s]");
    v("synapse_gain_max", synapse_gain_max,
      "per-synapse NLMS of every unit: bound on each synapse's in-flight gain "
      "eps*P_i/(1-gamma) (P_i: its trace-weighted input power); 0 = off [1]");
    v("bootstrap_unit_ratio", bootstrap_unit_ratio,
      "lambda per cascade unit: unit k's bootstrap rate -ln(lambda) is ratio^(k/(H-1)) times "
      "the first's (lambda_k = bootstrap_lambda^(ratio^(k/(H-1)))); 1 = one lambda [1, > 0]");
  }
};

class CascadeCritic final : public Critic {
 public:
  // Validates p; hidden weights ~ U(+-hidden_init_range) drawn from rng row by row.
  CascadeCritic(const CascadeCriticParams& p, int n_inputs, Rng& rng);

  double step(std::span<const double> x, double reward) override;
  void terminate(double reward) override;
  void truncate() override;
  double predict(std::span<const double> x) const override;
  void set_step_sizes(double hidden_step, double output_step) override;
  bool finite() const override;
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;

  Eigen::VectorXd hidden_outputs() const { return h_; }  // h_1..h_H of the last forward
  const CascadeCriticParams& params() const { return p_; }
  int hidden_units() const { return p_.hidden_units; }
  double gamma() const { return p_.gamma; }
  double hidden_step() const { return eps_h_; }
  double output_step() const { return readout_.step(); }
  // r is multiplied by this before it is used as a target: 1/(1-gamma) in reward units, else 1.
  double target_scale() const { return target_scale_; }

  // The units, and their weights and traces gathered, for tests and analysis. Row k of the
  // hidden matrices belongs to unit k; its last column is the weight on the bias input. The
  // readout's last entry multiplies readout_bias.
  const SupervisedTrace& hidden_unit(int k) const { return hidden_[static_cast<std::size_t>(k)]; }
  const SupervisedTrace& readout() const { return readout_; }
  RowMatrix hidden_weights() const;
  const Eigen::VectorXd& readout_weights() const { return readout_.weights(); }
  RowMatrix hidden_trace1() const;
  RowMatrix hidden_trace2() const;
  const Eigen::VectorXd& readout_trace1() const { return readout_.trace1(); }
  const Eigen::VectorXd& readout_trace2() const { return readout_.trace2(); }
  // Trace-weighted input power sum_i gamma^(t-i) |dy_i/dtheta|^2 of each hidden unit and of
  // the readout (maintained always; used by tail_gain_max).
  Eigen::VectorXd hidden_power() const;
  double readout_power() const { return readout_.power(); }
  // The readout's power weighted as its traces are (= readout_power() without normalization).
  double readout_weighted_power() const { return readout_.weighted_power(); }
  void set_hidden_weights(const RowMatrix& u);
  void set_readout_weights(const Eigen::VectorXd& w);

 private:
  // The update with r(t), using the traces up to t-1; `bootstrap` is V(t) by the weights
  // before it (used when bootstrap_lambda < 1).
  void learn(double reward, double bootstrap);
  double value_at_input() const;  // V of xb_ without touching the forward buffers
  void clear_traces();

  CascadeCriticParams p_;
  Activation act_;
  double eps_h_;
  double target_scale_;
  std::vector<SupervisedTrace> hidden_;  // H units on [x, bias_input]
  SupervisedTrace readout_;              // on [h_1..h_H, readout_bias], NLMS-weighted
  // Buffers of the last forward, preallocated so step() never allocates.
  Eigen::VectorXd xb_;               // [x, bias_input]
  Eigen::VectorXd h_;                // h_k = phi(u_k . xb)
  Eigen::VectorXd dh_;               // phi'(u_k . xb)
  Eigen::VectorXd hb_;               // [h, readout_bias]
  mutable Eigen::VectorXd hb_boot_;  // scratch of value_at_input()
};

}  // namespace cac::core
