// Linear TD(lambda) critic and the complete-serial-compound (tapped delay line) stimulus code:
// the model class of Pan et al. (2005), the baseline the paper's Figure 3 is compared with.
#pragma once

#include <span>

#include <Eigen/Dense>

namespace cac::core {

struct TdLambdaParams {
  double gamma = 0.98;  // [1/step] discount per step; same as the cascade critic's
  double lambda = 0.9;  // [1] trace decay (Pan et al.: lambda ~ 0.9)
  // [1/step] learning rate. Small on purpose: Pan et al.'s early "cue 2 > cue 1" needs
  // alpha <= ~0.005 (the cue-1 response overtakes at ~0.5/alpha trials).
  double alpha = 0.005;
  // [steps] length of each delay line. 26 = from cue 1 (step 14) to the last step of the 40-step
  // trial, so every trial step after a cue has its own feature (cue 2's line runs 10 steps into
  // the gap).
  int taps = 26;

  // Throws UsageError naming the first bad field.
  void validate() const;

  template <class V>
  void visit(V& v) {
    v("gamma", gamma, "discount per step");
    v("lambda", lambda, "eligibility trace decay, in [0, 1]");
    v("alpha", alpha, "learning rate per step");
    v("taps", taps, "delay-line length per stimulus [steps]");
  }
};

// Complete serial compound: each stimulus owns a line of `taps` binary features; an onset sets
// feature 0 of its line and the active feature moves one tap per step until it falls off the end.
// A new onset restarts the line. Features are ordered line by line.
class TappedDelayLine {
 public:
  TappedDelayLine(int lines, int taps);

  // Advances one step; `onsets[i]` starts line i at this step. Returns the feature vector.
  const Eigen::VectorXd& step(std::span<const bool> onsets);
  const Eigen::VectorXd& features() const { return phi_; }
  int size() const { return static_cast<int>(phi_.size()); }

 private:
  int taps_;
  Eigen::VectorXi age_;  // steps since each line's onset; >= taps_ when inactive
  Eigen::VectorXd phi_;
};

// Linear TD(lambda) in the normalized units of the cascade critic: V estimates
// (1-gamma) * sum_k gamma^(k-1) r(t+k), so delta(t) = (1-gamma) r(t) + gamma V(t) - V(t-1) is the
// same signal, in the same units, as the one the experiment computes for the cascade.
// Weights start at zero (deterministic; runs differ only by their trial sequences).
class TdLambdaCritic {
 public:
  TdLambdaCritic(const TdLambdaParams& p, int n_features);

  // r(t) arrived with features phi(t): delta(t) from V(t) = w.phi(t) and the previous V(t-1),
  // w += alpha * delta(t) * e(t-1), then e(t) = gamma*lambda*e(t-1) + phi(t). Returns V(t), the
  // value that entered delta(t), so the delta recomputed from successive returns is exactly the
  // delta that drove learning.
  double step(std::span<const double> phi, double reward);
  double step(const Eigen::VectorXd& phi, double reward) {
    return step(std::span<const double>(phi.data(), static_cast<std::size_t>(phi.size())), reward);
  }
  // Terminal step: the reward arrives and V = 0 afterwards; learns, then clears the trace.
  void terminate(double reward);
  // Time-out: the future is unknown; clears the trace without learning.
  void truncate();

  double value() const { return value_; }      // V(t) of the last step
  double last_td() const { return last_td_; }  // delta(t) of the last step
  const Eigen::VectorXd& weights() const { return w_; }

 private:
  void learn(double td);

  TdLambdaParams params_;
  Eigen::VectorXd w_;
  Eigen::VectorXd e_;
  double value_ = 0.0;
  double last_td_ = 0.0;
};

}  // namespace cac::core
