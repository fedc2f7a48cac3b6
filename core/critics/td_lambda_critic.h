// Linear TD(lambda) (Sutton 1988) as a critic: with the complete-serial-compound code of its
// inputs (core/tapped_delay_line.h) the model class of Pan et al. (2005), the baseline the
// paper's Figure 3 is compared with.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "cac/core/critic.h"

namespace cac::core {

struct TdLambdaParams {
  double lambda = 0.9;  // [1] trace decay per step (Pan et al.: lambda ~ 0.9)
  // [1/step] learning rate. Small on purpose: Pan et al.'s early "cue 2 > cue 1" needs
  // alpha <= ~0.005 (the cue-1 response overtakes at ~0.5/alpha trials).
  double alpha = 0.005;

  // Throws UsageError naming the first bad field as prefix + name.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("lambda", lambda, "eligibility trace decay per step, in [0, 1]");
    v("alpha", alpha, "learning rate [per step]");
  }
};

// In the normalized units of the supervised-trace critics: V estimates
// (1-gamma) * sum_k gamma^(k-1) r(t+k), so delta(t) = (1-gamma) r(t) + gamma V(t) - V(t-1) is
// the same signal, in the same units, as the cascade's TD error. Weights start at zero
// (deterministic; runs differ only by their inputs).
class TdLambdaCritic final : public Critic {
 public:
  TdLambdaCritic(const TdLambdaParams& p, const CriticSetup& setup);

  // r(t) arrived with features phi(t): delta(t) from V(t) = w.phi(t) and the previous V(t-1),
  // w += alpha * delta(t) * e(t-1), then e(t) = gamma*lambda*e(t-1) + phi(t). Returns V(t),
  // the value that entered delta(t), so the delta recomputed from successive returns is
  // exactly the delta that drove learning. Throws RuntimeFailure if the weights diverge.
  double step(std::span<const double> phi, double reward) override;
  // Terminal step: the reward arrives and V = 0 afterwards; learns, then clears the trace.
  void terminate(double reward) override;
  // Time-out: clears the trace without learning; value() is kept.
  void truncate() override;
  double predict(std::span<const double> phi) const override;
  void set_step_sizes(double hidden_step, double output_step) override;  // alpha = output_step
  bool finite() const override;
  std::unique_ptr<Critic> clone() const override;
  nlohmann::json to_json() const override;
  void from_json(const nlohmann::json& j) override;
  nlohmann::json constants() const override;

  double last_td() const { return last_td_; }  // delta(t) of the last step
  const Eigen::VectorXd& weights() const { return w_; }

 private:
  void learn(double td);

  TdLambdaParams params_;
  Eigen::VectorXd w_;
  Eigen::VectorXd e_;
  double last_td_ = 0.0;
};

}  // namespace cac::core
