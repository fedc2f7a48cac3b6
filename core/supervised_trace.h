// One unit trained by the supervised-trace rule of docs/learner.md §1: its weights, the traces
// e1/e2, the update with ridge, the terminal tail with its gain bound, the trace-weighted input
// power and the optional NLMS weighting. Every critic unit is one: the cascade's hidden units,
// its readout and the linear critic.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace cac::core {

// How eps*gamma/(1-gamma), the coefficient of the terminal tail, is rounded. The cascade and the
// linear critic evaluated it in a different order before they shared this unit; both orders are
// kept so that their results stay bit-identical (the values differ by at most one ulp).
enum class TailRounding {
  StepTimesRatio,  // eps * (gamma / (1 - gamma))   (cascade units)
  StepGammaFirst,  // (eps * gamma) / (1 - gamma)   (linear critic)
};

// The rule's constants, shared by the units of one critic (validated by the critic's params).
struct TraceRule {
  double gamma = 0.98;         // per-step discount of the traces, in (0, 1)
  double ridge = 0.0;          // lambda: theta <- (1 - eps*lambda) theta each update
  bool terminal_tail = true;   // apply the absorbing zero-reward tail at terminal steps
  double tail_gain_max = 0.0;  // bound on the tail's gain eps*gamma/(1-gamma)*P; 0 = unbounded
  double nlms_gain_max = 0.0;  // bound on the in-flight gain eps*P/(1-gamma); 0 = no NLMS
  // Per-synapse NLMS (issue 31, candidate (ii)): bound on each synapse's in-flight gain
  // eps*P_i/(1-gamma), P_i = sum beta^(t-j) (dy(j)/dtheta_i)^2 its own trace-weighted input
  // power; 0 = off. The synapses that carry the most input in the trace window learn the
  // slowest, the rarely driven ones at the full step.
  double synapse_gain_max = 0.0;
  TailRounding tail_rounding = TailRounding::StepTimesRatio;
  // Bootstrapping (docs/learner.md §1.1), per step in [0, 1]; 1 = the Monte-Carlo-like rule.
  // < 1: the traces decay by beta = gamma*lambda and each target mixes the reward with a
  // bootstrap prediction y(t) at weight a = gamma(1-lambda)/(1-gamma): the TD(lambda) fixed point.
  double bootstrap_lambda = 1.0;
};

class SupervisedTrace {
 public:
  // `inputs` weights, all 0, and step size eps [per step].
  SupervisedTrace(int inputs, const TraceRule& rule, double step);

  // theta . x: the unit's net input (its output for a linear unit). x has inputs() entries.
  double net(const Eigen::VectorXd& x) const { return theta_.dot(x); }
  // r~(t) arrived (before the forward pass of step t):
  //   theta <- (1 - eps*ridge) theta - eps (e1 - target e2)                    (lambda = 1)
  //   theta <- (1 - eps*ridge) theta - eps ((1+a) e1 - (target + a bootstrap) e2)  (lambda < 1)
  // with bootstrap the prediction y(t) of the new state by the weights before this update
  // (ignored when lambda = 1; 0 at a terminal state).
  void learn(double target, double bootstrap = 0.0);
  // Whether learn() uses its bootstrap argument (lambda < 1): the critic then needs y(t) first.
  bool bootstraps() const { return mix_ != 0.0; }
  // a = gamma (1 - lambda) / (1 - gamma): the bootstrap's weight against the reward's.
  double bootstrap_weight() const { return mix_; }
  // beta = gamma * lambda: the decay of the traces and powers per step.
  double trace_decay() const { return beta_; }
  // After the forward pass of step t, with output y and gradient dy/dtheta = slope * x
  // (x_norm2 = |x|^2): e1 <- gamma e1 + omega y dy/dtheta, e2 <- gamma e2 + omega dy/dtheta,
  // P <- gamma P + |dy/dtheta|^2, Pw <- gamma Pw + omega |dy/dtheta|^2. omega = 1 without NLMS,
  // else 1 / (1 + eps P / ((1-gamma) nlms_gain_max)) with P including this sample.
  void accumulate(double y, double slope, const Eigen::VectorXd& x, double x_norm2);
  // Terminal tail: theta -= eps gamma/(1-gamma) tail_scale() e1 (nothing without terminal_tail).
  // The traces are kept; clear() them afterwards.
  void apply_tail();
  // The factor the tail is scaled by: min(1, tail_gain_max / (eps gamma/(1-gamma) Pw)), 1 when
  // unbounded.
  double tail_scale() const;
  void clear();  // traces and powers to 0

  int inputs() const { return static_cast<int>(theta_.size()); }
  double step() const { return eps_; }
  void set_step(double eps) { eps_ = eps; }
  bool finite() const;

  // State, for tests, analysis and save/restore.
  const Eigen::VectorXd& weights() const { return theta_; }
  const Eigen::VectorXd& trace1() const { return e1_; }
  const Eigen::VectorXd& trace2() const { return e2_; }
  double power() const { return power_; }                    // sum gamma^(t-i) |dy_i/dtheta|^2
  double weighted_power() const { return weighted_power_; }  // the same, weighted by omega_i
  // Each synapse's power sum_j beta^(t-j) (dy(j)/dtheta_i)^2 (empty without synapse_gain_max).
  const Eigen::VectorXd& synapse_power() const { return synapse_power_; }
  Eigen::VectorXd& weights() { return theta_; }
  // Sets the traces and powers (sizes must match; the caller checks shapes).
  void set_state(const Eigen::VectorXd& e1, const Eigen::VectorXd& e2, double power,
                 double weighted_power);
  // The unit's state, {"step", "weights", "e1", "e2", "power", "weighted_power"}, and back:
  // weights required, the rest optional (missing traces: an episode start; a missing weighted
  // power: the power, as before NLMS). A failed load changes nothing; throws cac::UsageError
  // naming the field (wrong shape, non-finite value).
  nlohmann::json state_json() const;
  void load_state(const nlohmann::json& j);

 private:
  TraceRule rule_;
  double beta_;  // trace decay gamma*lambda (= gamma exactly when lambda = 1)
  double mix_;   // a = gamma(1-lambda)/(1-gamma), exactly 0 when lambda = 1
  double eps_;
  Eigen::VectorXd theta_;
  Eigen::VectorXd e1_;  // sum gamma^(t-i) omega_i y(i) dy(i)/dtheta
  Eigen::VectorXd e2_;  // sum gamma^(t-i) omega_i dy(i)/dtheta
  double power_ = 0.0;
  double weighted_power_ = 0.0;
  Eigen::VectorXd synapse_power_;  // per synapse; sized only with synapse_gain_max > 0

  // accumulate() with per-synapse weights (out of line: off the default path).
  void accumulate_per_synapse(double y, double slope, const Eigen::VectorXd& x, double omega);
};

// learn() and accumulate() run for every unit at every step: forced inline (GCC declined on its
// own), so that a critic's loop over its units compiles to straight-line code; with calls the
// two-cue run was 15 % slower than with the pre-unit cascade code.
[[gnu::always_inline]] inline void SupervisedTrace::learn(double target, double bootstrap) {
  const double decay = 1.0 - eps_ * rule_.ridge;
  if (mix_ == 0.0) {  // lambda = 1: today's rule, operation for operation
    theta_ = decay * theta_ - eps_ * (e1_ - target * e2_);
    return;
  }
  theta_ = decay * theta_ - eps_ * ((1.0 + mix_) * e1_ - (target + mix_ * bootstrap) * e2_);
}

[[gnu::always_inline]] inline void SupervisedTrace::accumulate(double y, double slope,
                                                               const Eigen::VectorXd& x,
                                                               double x_norm2) {
  // The traces decay by beta; the gain's denominator stays 1 - gamma, since the step carries
  // 1 + a = (1-beta)/(1-gamma): eps (1+a) P / (1-beta) = eps P / (1-gamma).
  const double g = beta_;
  const double sample_power = slope * slope * x_norm2;
  power_ = g * power_ + sample_power;
  if (rule_.synapse_gain_max > 0.0) {
    accumulate_per_synapse(
        y, slope, x,
        rule_.nlms_gain_max > 0.0
            ? 1.0 / (1.0 + eps_ * power_ / ((1.0 - rule_.gamma) * rule_.nlms_gain_max))
            : 1.0);
    return;
  }
  if (rule_.nlms_gain_max > 0.0) {
    // NLMS weight of this sample from the power up to and including it: it depends on the
    // past only, so the fixed point is unchanged.
    const double omega = 1.0 / (1.0 + eps_ * power_ / ((1.0 - rule_.gamma) * rule_.nlms_gain_max));
    const double w = omega * slope;
    e1_ = g * e1_ + (w * y) * x;
    e2_ = g * e2_ + w * x;
    weighted_power_ = g * weighted_power_ + omega * sample_power;
  } else {
    e1_ = g * e1_ + (y * slope) * x;
    e2_ = g * e2_ + slope * x;
    weighted_power_ = power_;
  }
}

}  // namespace cac::core
