// One linear unit on [x, bias_input] trained by the supervised-trace rule: the "linear critic
// on raw inputs" ablation. Its unit is NLMS-weighted like the cascade's readout (it is a
// readout on the inputs); its weights start at 0.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "cac/core/critic.h"
#include "cac/core/critics/trace_critic.h"
#include "cac/core/supervised_trace.h"

namespace cac::core {

struct LinearCriticParams {
  double output_step = 1e-3;  // epsilon of the unit [per step], fixed rule
  TraceCriticParams trace;    // the keys every trace critic has

  // Throws cac::UsageError naming the first bad field as prefix + name.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    trace.visit(v);
    if (trace.step_rule == StepRule::Fixed) {
      v("output_step", output_step, "step size of the linear unit [per step]");
    }
  }
};

class LinearCritic final : public Critic {
 public:
  LinearCritic(const LinearCriticParams& p, const CriticSetup& setup);

  double step(std::span<const double> x, double reward) override;
  void terminate(double reward) override;
  void truncate() override;
  double predict(std::span<const double> x) const override;
  // The linear unit uses output_step; hidden_step is ignored.
  void set_step_sizes(double hidden_step, double output_step) override;
  bool finite() const override;
  std::unique_ptr<Critic> clone() const override;
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;
  nlohmann::json constants() const override;

  double target_scale() const { return c_.target_scale; }
  const SupervisedTrace& unit() const { return unit_; }
  const Eigen::VectorXd& weights() const { return unit_.weights(); }  // last: bias_input
  const Eigen::VectorXd& trace1() const { return unit_.trace1(); }
  const Eigen::VectorXd& trace2() const { return unit_.trace2(); }
  double power() const { return unit_.power(); }
  void set_weights(const Eigen::VectorXd& w);

 private:
  LinearCriticParams p_;
  TraceConstants c_;
  SupervisedTrace unit_;
  Eigen::VectorXd xb_;  // [x, bias_input], preallocated
};

}  // namespace cac::core
