// One unit trained by the supervised-trace rule of docs/learner.md §1: its weights, the traces
// e1/e2, the update with ridge, the terminal tail with its gain bound, the trace-weighted input
// power and the optional NLMS weighting. Every critic unit is one: the cascade's hidden units,
// its readout and the linear critic.
#pragma once

#include <Eigen/Core>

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
  TailRounding tail_rounding = TailRounding::StepTimesRatio;
};

class SupervisedTrace {
 public:
  // `inputs` weights, all 0, and step size eps [per step].
  SupervisedTrace(int inputs, const TraceRule& rule, double step);

  // theta . x: the unit's net input (its output for a linear unit). x has inputs() entries.
  double net(const Eigen::VectorXd& x) const { return theta_.dot(x); }
  // r~(t) arrived (before the forward pass of step t):
  //   theta <- (1 - eps*lambda) theta - eps (e1 - target e2).
  void learn(double target);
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
  Eigen::VectorXd& weights() { return theta_; }
  // Sets the traces and powers (sizes must match; the caller checks shapes).
  void set_state(const Eigen::VectorXd& e1, const Eigen::VectorXd& e2, double power,
                 double weighted_power);

 private:
  TraceRule rule_;
  double eps_;
  Eigen::VectorXd theta_;
  Eigen::VectorXd e1_;  // sum gamma^(t-i) omega_i y(i) dy(i)/dtheta
  Eigen::VectorXd e2_;  // sum gamma^(t-i) omega_i dy(i)/dtheta
  double power_ = 0.0;
  double weighted_power_ = 0.0;
};

// learn() and accumulate() run for every unit at every step: forced inline (GCC declined on its
// own), so that a critic's loop over its units compiles to straight-line code; with calls the
// two-cue run was 15 % slower than with the pre-unit cascade code.
[[gnu::always_inline]] inline void SupervisedTrace::learn(double target) {
  const double decay = 1.0 - eps_ * rule_.ridge;
  theta_ = decay * theta_ - eps_ * (e1_ - target * e2_);
}

[[gnu::always_inline]] inline void SupervisedTrace::accumulate(double y, double slope,
                                                               const Eigen::VectorXd& x,
                                                               double x_norm2) {
  const double g = rule_.gamma;
  const double sample_power = slope * slope * x_norm2;
  power_ = g * power_ + sample_power;
  if (rule_.nlms_gain_max > 0.0) {
    // NLMS weight of this sample from the power up to and including it: it depends on the
    // past only, so the fixed point is unchanged.
    const double omega = 1.0 / (1.0 + eps_ * power_ / ((1.0 - g) * rule_.nlms_gain_max));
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
