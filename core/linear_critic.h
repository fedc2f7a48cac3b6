// One linear unit on [x, bias_input] trained by the supervised-trace rule: the "linear critic
// on raw inputs" ablation. Uses CascadeCriticParams' gamma, output_step, ridge, bias_input and
// reward_units, terminal_tail and tail_gain_max; its weights start at 0.
#pragma once

#include <span>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/cascade_critic.h"
#include "core/critic.h"

namespace cac::core {

class LinearCritic final : public Critic {
 public:
  LinearCritic(const CascadeCriticParams& p, int n_inputs);

  std::string_view kind() const override { return "linear"; }
  int input_dim() const override { return n_inputs_; }
  double step(std::span<const double> x, double reward) override;
  void terminate(double reward) override;
  void truncate() override;
  double value() const override { return v_; }
  double predict(std::span<const double> x) const override;
  // The linear unit uses output_step; hidden_step is ignored.
  void set_step_sizes(double hidden_step, double output_step) override;
  bool finite() const override;
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;

  double gamma() const { return p_.gamma; }
  double target_scale() const { return target_scale_; }
  const Eigen::VectorXd& weights() const { return w_; }  // last entry multiplies bias_input
  const Eigen::VectorXd& trace1() const { return e1_; }
  const Eigen::VectorXd& trace2() const { return e2_; }
  double power() const { return power_; }
  void set_weights(const Eigen::VectorXd& w);

 private:
  void learn(double reward);

  CascadeCriticParams p_;
  int n_inputs_;
  double eps_;
  double target_scale_;
  Eigen::VectorXd w_;
  Eigen::VectorXd e1_;
  Eigen::VectorXd e2_;
  double power_ = 0.0;  // sum gamma^(t-i) |xb(i)|^2, for tail_gain_max
  Eigen::VectorXd xb_;  // [x, bias_input], preallocated
  double v_ = 0.0;
};

}  // namespace cac::core
