// A small episodic Markov reward process with an absorbing terminal state, its exact
// normalized discounted return by dynamic programming, the TD(lambda) fixed point of a linear
// predictor on given features, and a driver that trains any Critic on it with one-hot
// (tabular) inputs, so the fixed point is exactly representable, or on given features.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "cac/base/rng.h"
#include "cac/core/critic.h"

namespace cac::core::test {

// A critic on its own: `n_inputs` inputs, discount gamma, every parameter per step (no clock).
inline CriticSetup per_step(int n_inputs, double gamma = 0.98) { return {n_inputs, gamma, 0.0}; }

struct Mrp {
  static constexpr int kStates = 4;          // non-terminal states 0..3
  static constexpr int kTerminal = kStates;  // absorbing
  // P(s, s') over s' = 0..4 and the reward R(s, s') received on the transition.
  Eigen::Matrix<double, kStates, kStates + 1> p;
  Eigen::Matrix<double, kStates, kStates + 1> r;
  Mrp() {
    p << 0.2, 0.6, 0.0, 0.0, 0.2,  //
        0.1, 0.1, 0.7, 0.0, 0.1,   //
        0.0, 0.3, 0.0, 0.6, 0.1,   //
        0.0, 0.0, 0.4, 0.3, 0.3;
    r << 0.0, 0.5, 0.0, 0.0, -1.0,  //
        0.0, 0.0, 0.2, 0.0, -1.0,   //
        0.0, -0.3, 0.0, 1.0, -1.0,  //
        0.0, 0.0, 0.0, 0.4, 1.0;
  }
  // W(s) = E[sum_{k>=1} gamma^(k-1) r(t+k) | s_t = s], W(terminal) = 0; returns (1-gamma) W.
  Eigen::Vector4d normalized_return(double gamma) const {
    Eigen::Matrix4d a = Eigen::Matrix4d::Identity() - gamma * p.leftCols<kStates>();
    Eigen::Vector4d b = (p.cwiseProduct(r)).rowwise().sum();
    return (1.0 - gamma) * a.partialPivLu().solve(b);
  }
  // Expected visits of each state per episode from the uniform start: d = mu0 (I - P)^-1.
  Eigen::Vector4d visits() const {
    const Eigen::Matrix4d a = Eigen::Matrix4d::Identity() - p.leftCols<kStates>();
    const Eigen::RowVector4d mu0 = Eigen::RowVector4d::Constant(1.0 / kStates);
    return a.transpose().partialPivLu().solve(mu0.transpose());
  }
  // The predictions phi theta* at the fixed point of linear TD(lambda) in normalized units,
  // weighted by the visits d: theta* solves Phi' D (E[G^lambda] - Phi theta) = 0 with
  //   E[G^lambda] = (I - gamma lambda P)^-1 ((1-gamma) rbar + gamma (1-lambda) P Phi theta),
  // rbar(s) = sum_s' P(s,s') R(s,s'), the terminal's value 0. lambda = 1: the Monte-Carlo
  // projection; one-hot features: the DP value for every lambda.
  Eigen::Vector4d td_lambda_fixed_point(const Eigen::MatrixXd& phi, double gamma,
                                        double lambda) const {
    const Eigen::Matrix4d pn = p.leftCols<kStates>();
    const Eigen::Matrix4d m =
        (Eigen::Matrix4d::Identity() - gamma * lambda * pn).partialPivLu().inverse();
    const Eigen::Vector4d rbar = (p.cwiseProduct(r)).rowwise().sum();
    const Eigen::MatrixXd d = visits().asDiagonal();
    const Eigen::MatrixXd a = phi.transpose() * d * (phi - gamma * (1.0 - lambda) * m * pn * phi);
    const Eigen::VectorXd b = (1.0 - gamma) * phi.transpose() * d * m * rbar;
    return phi * a.partialPivLu().solve(b);
  }
  int sample_next(int s, Rng& rng) const {
    double u = rng.uniform();
    for (int j = 0; j < kStates; ++j) {
      if (u < p(s, j)) return j;
      u -= p(s, j);
    }
    return kTerminal;
  }
};

inline std::array<double, Mrp::kStates> one_hot(int s) {
  std::array<double, Mrp::kStates> x{};
  x[static_cast<std::size_t>(s)] = 1.0;
  return x;
}

// Trains `critic` for `episodes` episodes with steps eps_n = eps0 / (1 + n / n0) (Robbins-
// Monro), and returns the Polyak average of the predictions over the second half of the run.
// The same on the inputs features(s) (a std::vector<double> per state).
template <class SetSteps, class Features>
Eigen::Vector4d train_on_mrp_features(Critic& critic, const Mrp& mrp, int episodes, double n0,
                                      SetSteps set_steps, Rng& rng, Features features) {
  Eigen::Vector4d avg = Eigen::Vector4d::Zero();
  int n_avg = 0;
  for (int ep = 0; ep < episodes; ++ep) {
    set_steps(1.0 / (1.0 + ep / n0));
    int s = static_cast<int>(rng.uniform() * Mrp::kStates);
    auto x = features(s);
    critic.step(x, 0.0);
    for (;;) {
      const int next = mrp.sample_next(s, rng);
      const double reward = mrp.r(s, next);
      if (next == Mrp::kTerminal) {
        critic.terminate(reward);
        break;
      }
      s = next;
      x = features(s);
      critic.step(x, reward);
    }
    if (ep >= episodes / 2) {
      for (int k = 0; k < Mrp::kStates; ++k) avg[k] += critic.predict(features(k));
      ++n_avg;
    }
  }
  return avg / n_avg;
}

template <class SetSteps>
Eigen::Vector4d train_on_mrp(Critic& critic, const Mrp& mrp, int episodes, double n0,
                             SetSteps set_steps, Rng& rng) {
  return train_on_mrp_features(critic, mrp, episodes, n0, set_steps, rng, one_hot);
}

}  // namespace cac::core::test
