// The neural cascade critic (paper §III-A/B): H sibling nonlinear units on the inputs, each
// trained by supervised eligibility traces toward the residual the units before it leave,
// and a linear readout over [h_1..h_H, 1] trained toward the reward. Every update is local.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "cac/base/rng.h"
#include "cac/core/activation.h"
#include "cac/core/critic.h"
#include "cac/core/critics/cascade_params.h"
#include "cac/core/json_eigen.h"
#include "cac/core/supervised_trace.h"

namespace cac::core {

class CascadeCritic final : public Critic {
 public:
  // Validates p; hidden weights ~ U(+-hidden_init_range) drawn from rng row by row.
  CascadeCritic(const CascadeCriticParams& p, const CriticSetup& setup, Rng& rng);

  double step(std::span<const double> x, double reward) override;
  void terminate(double reward) override;
  void truncate() override;
  double predict(std::span<const double> x) const override;
  void set_step_sizes(double hidden_step, double output_step) override;
  bool finite() const override;
  std::unique_ptr<Critic> clone() const override;
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;
  nlohmann::json constants() const override;

  Eigen::VectorXd hidden_outputs() const { return h_; }  // h_1..h_H of the last forward
  const CascadeCriticParams& params() const { return p_; }
  int hidden_units() const { return p_.hidden_units; }
  double hidden_step() const { return eps_h_; }
  double output_step() const { return readout_.step(); }
  // r is multiplied by this before it is used as a target: 1/(1-gamma) in reward units, else 1.
  double target_scale() const { return c_.target_scale; }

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
  // The save layout of 0.2.0 (gathered matrices) in today's (one state per unit).
  nlohmann::json upgraded(const nlohmann::json& j) const;

  CascadeCriticParams p_;
  TraceConstants c_;
  Activation act_;
  double eps_h_;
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
