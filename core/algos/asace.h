// The algorithm asace: the ASE/ACE pair of Barto, Sutton & Anderson (1983) as an Agent, a noisy
// threshold unit (ASE, the actor) taught by the internal reinforcement r_hat of a linear
// predictor (ACE, the critic). Works on any input vector; on the cart-pole the task feeds it
// the one-hot box code (core/box_code.h). Its parameters are the 1983 paper's by default
// (IEEE SMC 13(5), p. 841: alpha 1000, beta 0.5, gamma 0.95, delta 0.9, lambda 0.8, sigma 0.01).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/rng.h"
#include "cac/core/agent.h"

namespace cac::core {

struct AseAceParams {
  double alpha = 1000.0;    // ASE step: w += alpha * r_hat * e [1]
  double delta = 0.9;       // ASE trace decay: e = delta e + (1 - delta) y x [per step]
  double noise_std = 0.01;  // ASE Gaussian noise sigma added before the threshold [1]
  double beta = 0.5;        // ACE step: v += beta * r_hat * xbar [1]
  double lambda = 0.8;      // ACE trace decay: xbar = lambda xbar + (1 - lambda) x [per step]
  double gamma = 0.95;      // ACE discount in r_hat = r + gamma p(t) - p(t-1) [per step]

  // Throws cac::UsageError "<prefix>key: ..." naming the first bad field.
  void validate(const std::string& prefix) const {
    auto check = [&](const char* key, double v, double lo, double hi) {
      if (!std::isfinite(v) || v < lo || v > hi) {
        throw UsageError(prefix + key + ": must be in [" + format_double(lo) + ", " +
                         format_double(hi) + "], got " + format_double(v));
      }
    };
    constexpr double kMaxStep = 1e9;  // any finite step is allowed; this only rejects overflow
    check("alpha", alpha, 0.0, kMaxStep);
    check("delta", delta, 0.0, 1.0);
    check("noise_std", noise_std, 0.0, kMaxStep);
    check("beta", beta, 0.0, kMaxStep);
    check("lambda", lambda, 0.0, 1.0);
    check("gamma", gamma, 0.0, 1.0);
  }

  template <class V>
  void visit(V& v) {
    v("alpha", alpha, "ASE step on the eligibility trace [1]");
    v("delta", delta, "ASE eligibility decay per step, in [0, 1]");
    v("noise_std", noise_std, "ASE Gaussian noise std before the sign threshold [1]");
    v("beta", beta, "ACE step on the input trace [1]");
    v("lambda", lambda, "ACE input-trace decay per step, in [0, 1]");
    v("gamma", gamma, "ACE discount per step of the internal reinforcement, in [0, 1]");
  }
};

// The algorithm's keys: agent.asace.*.
struct AsaceParams {
  AseAceParams asace;

  void validate(std::string_view prefix = "") const {
    asace.validate(std::string(prefix) + "asace.");
  }
  template <class V>
  void visit(V& v) {
    v.nested("asace", asace);
  }
};

// One step t, with input x(t) and reward r(t) (eqs. of the 1983 paper; choices in
// docs/asace.md):
//   p(t)      = v . x(t)                  (0 if the step is a failure)
//   r_hat(t)  = r(t) + gamma p(t) - p(t-1)     (0 at the first step of an episode)
//   w        += alpha r_hat(t) e;   v += beta r_hat(t) xbar
//   y(t)      = +1 if w . x(t) + noise >= 0 else -1,  noise ~ N(0, noise_std^2)
//   e         = delta e + (1 - delta) y(t) x(t);   xbar = lambda xbar + (1 - lambda) x(t)
// p(t-1) is v . x(t-1) with the weights after the update at t-1 (as in Sutton's reference
// program), so both predictions in r_hat(t) come from the same weights. Traces are cleared
// at every episode end.
class AseAceAgent final : public Agent {
 public:
  // Weights start at zero; the noise stream from derive_seed(seed, "ase"). action_dim must be 1.
  // cfg (saved with the agent) holds AsaceParams.
  AseAceAgent(const AgentConfig& cfg, const AgentShape& shape);

  std::string_view algo() const override { return cfg_.algo_name(); }
  void begin_episode() override;
  void act(std::span<const double> obs, double reward, std::span<double> action) override;
  void end_episode(std::span<const double> obs, double reward, EpisodeEnd end) override;
  double value() const override { return p_; }
  double intrinsic_reward() const override { return r_hat_; }
  // Off => y = sign(w . x) without noise and the ASE trace stays clear (the ASE does not
  // learn); the ACE keeps learning.
  void set_exploration(bool on) override { explore_ = on; }
  int observation_dim() const override { return static_cast<int>(w_.size()); }
  int action_dim() const override { return 1; }
  bool finite() const override;
  nlohmann::json to_json() const override;
  void restore_state(const nlohmann::json& state) override;

  const Eigen::VectorXd& ase_weights() const { return w_; }
  const Eigen::VectorXd& ace_weights() const { return v_; }
  const Eigen::VectorXd& ase_trace() const { return e_; }
  const Eigen::VectorXd& ace_trace() const { return xbar_; }

 private:
  void check_obs(std::span<const double> obs) const;
  void learn(double reward, double p);  // r_hat from p(t) and p(t-1), then both weight updates

  AgentConfig cfg_;
  AseAceParams q_;
  double dt_;
  std::uint64_t seed_;
  Eigen::VectorXd w_, e_;     // ASE weights and eligibility
  Eigen::VectorXd v_, xbar_;  // ACE weights and input trace
  Rng noise_rng_;
  bool explore_ = true;
  bool first_step_ = true;
  double p_ = 0.0;       // p(t) of the last step
  double p_prev_ = 0.0;  // v . x(t-1) after the update at t-1
  double r_hat_ = 0.0;
};

}  // namespace cac::core
