// Tests of the supervised-trace unit (docs/learner.md §1): the trace identity (with and without
// NLMS weights), the update with ridge, the terminal tail as the sum of the zero-reward
// updates, its gain bound (never overshoots, for any step), the NLMS in-flight gain bound, and
// the bootstrapped rule (§1.1): lambda = 1 is today's rule bit for bit, lambda < 1 its update,
// decay and tail.
// The fixed points on an episodic MRP are tested on the critics built of these units
// (cascade_critic_test, linear_critic_test).
#include "cac/core/supervised_trace.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/rng.h"

namespace cac::core {
namespace {

Eigen::VectorXd random_vector(Rng& rng, int n, double range) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = rng.uniform(-range, range);
  return v;
}

// A tanh unit y = tanh(theta . x), dy/dtheta = (1 - y^2) x, frozen (eps = 0) so that
//   e1 - r e2 = sum_i gamma^(t-i) omega_i (y(i) - r) dy(i)/dtheta
// = d/dtheta 1/2 sum_i gamma^(t-i) omega_i (y(i) - r)^2 for every r, the powers are
// sum_i gamma^(t-i) (omega_i) |dy(i)/dtheta|^2, and omega_i = 1 without NLMS.
TEST(SupervisedTrace, TracesAreTheGradientOfTheDiscountedSquaredError) {
  for (double nlms : {0.0, 0.5}) {
    TraceRule rule;
    rule.gamma = 0.9;
    rule.nlms_gain_max = nlms;
    const int n = 4;
    const double eps = nlms > 0.0 ? 0.05 : 0.0;  // omega needs eps > 0; learn() is never called
    SupervisedTrace unit(n, rule, eps);
    Rng rng(7);
    unit.weights() = random_vector(rng, n, 0.8);
    const double r = 0.37;
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(n);
    double power = 0.0;
    double weighted = 0.0;
    for (int t = 0; t < 30; ++t) {
      const Eigen::VectorXd x = random_vector(rng, n, 1.0);
      const double y = std::tanh(unit.net(x));
      const double slope = 1.0 - y * y;
      unit.accumulate(y, slope, x, x.squaredNorm());
      power = rule.gamma * power + slope * slope * x.squaredNorm();
      const double omega =
          nlms > 0.0 ? 1.0 / (1.0 + eps * power / ((1.0 - rule.gamma) * nlms)) : 1.0;
      grad = rule.gamma * grad + omega * (y - r) * slope * x;
      weighted = rule.gamma * weighted + omega * slope * slope * x.squaredNorm();
    }
    EXPECT_LE((unit.trace1() - r * unit.trace2() - grad).norm(), 1e-12 * grad.norm()) << nlms;
    EXPECT_NEAR(unit.power(), power, 1e-12 * power);
    EXPECT_NEAR(unit.weighted_power(), weighted, 1e-12 * weighted);
    if (nlms > 0.0) {
      EXPECT_LT(weighted, power);
    } else {
      EXPECT_EQ(unit.weighted_power(), unit.power());
    }
  }
}

// theta <- (1 - eps lambda) theta - eps (e1 - target e2), to rounding.
TEST(SupervisedTrace, UpdateWithRidge) {
  TraceRule rule;
  rule.gamma = 0.95;
  rule.ridge = 0.5;
  SupervisedTrace unit(3, rule, 0.02);
  Rng rng(3);
  unit.weights() = random_vector(rng, 3, 1.0);
  for (int t = 0; t < 5; ++t) {
    const Eigen::VectorXd x = random_vector(rng, 3, 1.0);
    unit.accumulate(unit.net(x), 1.0, x, x.squaredNorm());
  }
  const Eigen::VectorXd expected =
      (1.0 - 0.02 * 0.5) * unit.weights() - 0.02 * (unit.trace1() - 0.7 * unit.trace2());
  unit.learn(0.7);
  EXPECT_LE((unit.weights() - expected).norm(), 1e-15);
}

// After a terminal step every later target and output is 0, so the updates that would follow,
// -eps gamma^n e1 (n >= 1, the trace only decaying), sum to the one tail update. Both roundings
// of the coefficient agree to an ulp; without terminal_tail nothing happens.
TEST(SupervisedTrace, TailIsTheSumOfTheZeroRewardUpdates) {
  for (TailRounding rounding : {TailRounding::StepTimesRatio, TailRounding::StepGammaFirst}) {
    TraceRule rule;
    rule.gamma = 0.9;
    rule.tail_rounding = rounding;
    SupervisedTrace unit(3, rule, 0.03);
    Rng rng(5);
    unit.weights() = random_vector(rng, 3, 1.0);
    for (int t = 0; t < 8; ++t) {
      const Eigen::VectorXd x = random_vector(rng, 3, 1.0);
      unit.accumulate(unit.net(x), 1.0, x, x.squaredNorm());
    }
    Eigen::VectorXd expected = unit.weights();
    double decay = 1.0;
    for (int k = 1; k < 2000; ++k) {
      decay *= rule.gamma;
      expected -= 0.03 * decay * unit.trace1();
    }
    unit.apply_tail();
    EXPECT_LE((unit.weights() - expected).norm(), 1e-13 * expected.norm());
    rule.terminal_tail = false;
    SupervisedTrace off(3, rule, 0.03);
    off.weights() = unit.weights();
    off.set_state(unit.trace1(), unit.trace2(), unit.power(), unit.weighted_power());
    off.apply_tail();
    EXPECT_EQ(off.weights(), unit.weights());
  }
}

// tail_gain_max. With the unit frozen during the episode (eps = 0) its trace is e1 = M w0,
// M = sum_i gamma^(T-i) f_i f_i^T, and the tail is w0 -> (I - a M) w0. Claims: (1) power = tr M;
// (2) a tr M = min(g, tail_gain_max), g = eps gamma/(1-gamma) tr M the unbounded gain; (3) with
// tail_gain_max = 1 the eigenvalues of I - a M lie in [0, 1] for every step size: the tail
// shrinks each eigen-component of the predictions without flipping its sign, so it never
// overshoots the zero target and never increases the tail loss sum_i gamma^(T-i) (w . f_i)^2;
// (4) unbounded, a large step does overshoot (eigenvalue < -1).
TEST(SupervisedTrace, BoundedTailNeverOvershootsForAnyStep) {
  for (double eps : {1e-4, 1e-3, 1e-2, 1e-1, 1.0, 1e2}) {
    for (double bound : {0.0, 1.0}) {
      TraceRule rule;
      rule.gamma = 0.95;
      rule.tail_gain_max = bound;
      SupervisedTrace unit(4, rule, 0.0);
      const Eigen::VectorXd w0 = (Eigen::VectorXd(4) << 0.7, -0.4, 0.9, 0.3).finished();
      unit.weights() = w0;
      Eigen::MatrixXd m = Eigen::MatrixXd::Zero(4, 4);
      Rng xs(12);
      for (int t = 0; t < 40; ++t) {
        Eigen::VectorXd f = random_vector(xs, 4, 1.0);
        f[3] = 1.0;  // a constant feature, as a readout's bias
        unit.accumulate(unit.net(f), 1.0, f, f.squaredNorm());
        m = rule.gamma * m + f * f.transpose();
      }
      EXPECT_NEAR(unit.power(), m.trace(), 1e-12 * m.trace());
      EXPECT_LE((unit.trace1() - m * w0).norm(), 1e-12 * (m * w0).norm());
      unit.set_step(eps);
      unit.apply_tail();
      const Eigen::VectorXd tail = unit.weights() - w0;
      const double a = -tail.dot(m * w0) / (m * w0).squaredNorm();  // tail = -a M w0
      EXPECT_LE((tail + a * (m * w0)).norm(), 1e-9 * tail.norm() + 1e-300);
      const double g = eps * rule.gamma / (1.0 - rule.gamma) * m.trace();
      const double expected_gain = bound > 0.0 ? std::min(g, bound) : g;
      EXPECT_NEAR(a * m.trace(), expected_gain, 1e-9 * expected_gain) << "eps " << eps;
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd::Identity(4, 4) - a * m);
      const double lo = es.eigenvalues().minCoeff();
      const double loss0 = w0.dot(m * w0);
      const Eigen::VectorXd w1 = unit.weights();
      if (bound > 0.0) {
        EXPECT_GE(lo, -1e-12) << "eps " << eps;
        EXPECT_LE(es.eigenvalues().maxCoeff(), 1.0 + 1e-12);
        EXPECT_LE(w1.dot(m * w1), loss0 * (1.0 + 1e-12)) << "eps " << eps;
      } else if (eps >= 1.0) {
        EXPECT_LT(lo, -1.0) << "the first-order tail should overshoot at eps " << eps;
        EXPECT_GT(w1.dot(m * w1), loss0);
      }
    }
  }
}

// NLMS: with a constant input the in-flight gain kappa = eps / (1-gamma) * (weighted power) is
// kappa0 / (1 + kappa0 / max) < max for every step (kappa0: the unnormalized gain), and
// -> kappa0 for small steps. The weighted power is also what the tail bound uses.
TEST(SupervisedTrace, NlmsBoundsTheInFlightGainForAnyStep) {
  for (double eps : {1e-7, 1e-5, 1e-3, 1e-1, 10.0, 1e3}) {
    TraceRule rule;
    rule.gamma = 0.98;
    rule.nlms_gain_max = 2.0;
    SupervisedTrace unit(3, rule, eps);
    const Eigen::Vector3d x(0.3, -0.2, 1.0);
    for (int t = 0; t < 2000; ++t) unit.accumulate(0.0, 1.0, x, x.squaredNorm());
    const double kappa0 = eps / (1.0 - rule.gamma) * unit.power();
    const double kappa = eps / (1.0 - rule.gamma) * unit.weighted_power();
    EXPECT_LT(kappa, rule.nlms_gain_max) << "eps " << eps;
    EXPECT_NEAR(kappa, kappa0 / (1.0 + kappa0 / rule.nlms_gain_max), 1e-9 * kappa) << eps;
    if (eps <= 1e-7) {
      EXPECT_NEAR(kappa / kappa0, 1.0, 1e-3);
    }
  }
}

// Today's rule (before bootstrapping existed), written out: the reference the unit must match
// bit for bit when lambda = 1. The expressions are the ones the unit evaluated.
struct ReferenceUnit {
  TraceRule rule;
  double eps;
  Eigen::VectorXd theta, e1, e2;
  double power = 0.0, weighted = 0.0;
  void learn(double target) {
    const double decay = 1.0 - eps * rule.ridge;
    theta = decay * theta - eps * (e1 - target * e2);
  }
  void accumulate(double y, double slope, const Eigen::VectorXd& x, double x_norm2) {
    const double g = rule.gamma;
    const double sample_power = slope * slope * x_norm2;
    power = g * power + sample_power;
    if (rule.nlms_gain_max > 0.0) {
      const double omega = 1.0 / (1.0 + eps * power / ((1.0 - g) * rule.nlms_gain_max));
      const double w = omega * slope;
      e1 = g * e1 + (w * y) * x;
      e2 = g * e2 + w * x;
      weighted = g * weighted + omega * sample_power;
    } else {
      e1 = g * e1 + (y * slope) * x;
      e2 = g * e2 + slope * x;
      weighted = power;
    }
  }
  void apply_tail() {
    if (!rule.terminal_tail) return;
    const double g = rule.gamma;
    const double coef = rule.tail_rounding == TailRounding::StepTimesRatio ? eps * (g / (1.0 - g))
                                                                           : eps * g / (1.0 - g);
    double scale = 1.0;
    if (rule.tail_gain_max > 0.0) {
      const double gain = eps * rule.gamma / (1.0 - rule.gamma) * weighted;
      if (gain > rule.tail_gain_max) scale = rule.tail_gain_max / gain;
    }
    theta -= (coef * scale) * e1;
    e1.setZero();
    e2.setZero();
    power = 0.0;
    weighted = 0.0;
  }
};

// lambda = 1 (the default) reproduces the rule as it was, bit for bit, on random episodes of
// random inputs, targets and bootstrap values, with ridge, NLMS, the bounded tail and both
// roundings: the weights are compared with ==.
TEST(SupervisedTrace, LambdaOneIsTheMonteCarloRuleBitForBit) {
  for (int variant = 0; variant < 4; ++variant) {
    TraceRule rule;
    rule.gamma = 0.97;
    rule.ridge = variant % 2 == 0 ? 0.0 : 0.3;
    rule.nlms_gain_max = variant >= 2 ? 0.7 : 0.0;
    rule.tail_gain_max = variant == 3 ? 1.0 : 0.0;
    rule.tail_rounding =
        variant % 2 == 0 ? TailRounding::StepTimesRatio : TailRounding::StepGammaFirst;
    ASSERT_EQ(rule.bootstrap_lambda, 1.0);
    const int n = 5;
    const double eps = 0.04;
    SupervisedTrace unit(n, rule, eps);
    EXPECT_FALSE(unit.bootstraps());
    EXPECT_EQ(unit.trace_decay(), rule.gamma);
    Rng rng(100 + static_cast<std::uint64_t>(variant));
    unit.weights() = random_vector(rng, n, 0.5);
    ReferenceUnit ref{rule, eps, unit.weights(), Eigen::VectorXd::Zero(n),
                      Eigen::VectorXd::Zero(n)};
    for (int episode = 0; episode < 20; ++episode) {
      const int length = 5 + static_cast<int>(rng.uniform() * 40.0);
      for (int t = 0; t < length; ++t) {
        const double target = rng.uniform(-1.0, 1.0);
        const double bootstrap = rng.uniform(-1.0, 1.0);  // must be ignored
        unit.learn(target, bootstrap);
        ref.learn(target);
        const Eigen::VectorXd x = random_vector(rng, n, 1.0);
        const double y = std::tanh(unit.net(x));
        const double slope = 1.0 - y * y;
        unit.accumulate(y, slope, x, x.squaredNorm());
        ref.accumulate(y, slope, x, x.squaredNorm());
      }
      const double last = rng.uniform(-1.0, 1.0);
      unit.learn(last, 0.0);
      ref.learn(last);
      unit.apply_tail();
      unit.clear();
      ref.apply_tail();
      ASSERT_TRUE(unit.weights() == ref.theta) << "variant " << variant << " episode " << episode;
    }
  }
}

// lambda < 1: the traces decay by beta = gamma lambda, and the update is
//   theta <- (1-eps ridge) theta - eps ((1+a) e1 - (target + a y) e2),  a =
//   gamma(1-lambda)/(1-gamma),
// i.e. a step eps (1+a) toward the mixed target (target + a y)/(1+a): 1 + a = (1-beta)/(1-gamma).
TEST(SupervisedTrace, BootstrappedUpdateMixesTheTargetWithThePrediction) {
  TraceRule rule;
  rule.gamma = 0.95;
  rule.ridge = 0.2;
  rule.bootstrap_lambda = 0.6;
  SupervisedTrace unit(3, rule, 0.02);
  const double beta = rule.gamma * rule.bootstrap_lambda;
  const double a = rule.gamma * (1.0 - rule.bootstrap_lambda) / (1.0 - rule.gamma);
  EXPECT_TRUE(unit.bootstraps());
  EXPECT_NEAR(unit.trace_decay(), beta, 1e-15);
  EXPECT_NEAR(unit.bootstrap_weight(), a, 1e-14);
  EXPECT_NEAR(1.0 + a, (1.0 - beta) / (1.0 - rule.gamma), 1e-13);
  Rng rng(9);
  unit.weights() = random_vector(rng, 3, 1.0);
  Eigen::VectorXd e1 = Eigen::VectorXd::Zero(3);
  Eigen::VectorXd e2 = e1;
  double power = 0.0;
  for (int t = 0; t < 12; ++t) {
    const Eigen::VectorXd x = random_vector(rng, 3, 1.0);
    const double y = unit.net(x);
    unit.accumulate(y, 1.0, x, x.squaredNorm());
    e1 = beta * e1 + y * x;
    e2 = beta * e2 + x;
    power = beta * power + x.squaredNorm();
  }
  EXPECT_LE((unit.trace1() - e1).norm(), 1e-13 * e1.norm());
  EXPECT_LE((unit.trace2() - e2).norm(), 1e-13 * e2.norm());
  EXPECT_NEAR(unit.power(), power, 1e-12 * power);
  const double target = 0.3;
  const double y_next = -0.45;
  const Eigen::VectorXd expected = (1.0 - 0.02 * rule.ridge) * unit.weights() -
                                   0.02 * (1.0 + a) * (e1 - (target + a * y_next) / (1.0 + a) * e2);
  unit.learn(target, y_next);
  EXPECT_LE((unit.weights() - expected).norm(), 1e-13 * expected.norm());
}

// Bootstrapped tail: after a terminal step the targets and the bootstrap values are 0, so the
// later updates -eps (1+a) beta^n e1 (n >= 1) sum to -eps beta/(1-gamma) e1.
TEST(SupervisedTrace, BootstrappedTailIsTheSumOfTheZeroTargetUpdates) {
  TraceRule rule;
  rule.gamma = 0.9;
  rule.bootstrap_lambda = 0.5;
  SupervisedTrace unit(3, rule, 0.03);
  Rng rng(15);
  unit.weights() = random_vector(rng, 3, 1.0);
  for (int t = 0; t < 8; ++t) {
    const Eigen::VectorXd x = random_vector(rng, 3, 1.0);
    unit.accumulate(unit.net(x), 1.0, x, x.squaredNorm());
  }
  Eigen::VectorXd expected = unit.weights();
  const double beta = rule.gamma * rule.bootstrap_lambda;
  const double a = unit.bootstrap_weight();
  double decay = 1.0;
  for (int k = 1; k < 2000; ++k) {
    decay *= beta;
    expected -= 0.03 * (1.0 + a) * decay * unit.trace1();
  }
  unit.apply_tail();
  EXPECT_LE((unit.weights() - expected).norm(), 1e-13 * expected.norm());
}

TEST(SupervisedTrace, ClearKeepsTheWeights) {
  SupervisedTrace unit(2, TraceRule{}, 0.1);
  const Eigen::Vector2d x(1.0, -1.0);
  unit.weights() = x;
  unit.accumulate(unit.net(x), 1.0, x, x.squaredNorm());
  EXPECT_GT(unit.trace1().norm(), 0.0);
  unit.clear();
  EXPECT_EQ(unit.trace1().norm() + unit.trace2().norm() + unit.power() + unit.weighted_power(),
            0.0);
  EXPECT_EQ(unit.weights(), Eigen::VectorXd(x));
  EXPECT_TRUE(unit.finite());
}

// The unit saves its whole state and a unit that loads it continues bit for bit; a bad state is
// refused and changes nothing; a state without traces loads as an episode start.
TEST(SupervisedTrace, SavesAndLoadsItsOwnState) {
  TraceRule rule;
  rule.nlms_gain_max = 1.0;
  SupervisedTrace a(3, rule, 0.05);
  Rng rng(3);
  for (int t = 0; t < 10; ++t) {
    const Eigen::VectorXd x = random_vector(rng, 3, 1.0);
    a.learn(t % 4 == 0 ? 1.0 : 0.0);
    a.accumulate(a.net(x), 1.0, x, x.squaredNorm());
  }
  SupervisedTrace b(3, rule, 0.5);
  b.load_state(nlohmann::json::parse(a.state_json().dump()));
  EXPECT_EQ(b.state_json(), a.state_json());
  for (int t = 0; t < 5; ++t) {
    const Eigen::VectorXd x = random_vector(rng, 3, 1.0);
    a.learn(0.5);
    b.learn(0.5);
    a.accumulate(a.net(x), 1.0, x, x.squaredNorm());
    b.accumulate(b.net(x), 1.0, x, x.squaredNorm());
    ASSERT_EQ(a.weights(), b.weights()) << t;
  }
  nlohmann::json bad = a.state_json();
  bad["e1"].push_back(0.0);
  const nlohmann::json before = b.state_json();
  EXPECT_THROW(b.load_state(bad), UsageError);
  EXPECT_EQ(b.state_json(), before);
  bad = a.state_json();
  bad["power"] = "x";
  EXPECT_THROW(b.load_state(bad), UsageError);
  SupervisedTrace c(3, rule, 0.05);
  c.load_state({{"weights", a.state_json()["weights"]}});
  EXPECT_EQ(c.weights(), a.weights());
  EXPECT_EQ(c.trace1().norm() + c.power(), 0.0);
}

// Per-synapse NLMS (issue 31, candidate (ii)), frozen unit: synapse i's samples enter its traces
// weighted by omega * omega_i, omega_i = 1 / (1 + eps P_i / ((1-gamma) max)) with P_i its own
// power including the sample, so e1 - r e2 is the gradient of the per-synapse weighted
// discounted squared error; the powers are as without it, the weighted power the sum of the
// weighted samples. Checked with and without the unit's NLMS on top.
TEST(SupervisedTrace, PerSynapseWeightsAreEachSynapsesOwnNlmsWeight) {
  for (double nlms : {0.0, 0.5}) {
    TraceRule rule;
    rule.gamma = 0.9;
    rule.nlms_gain_max = nlms;
    rule.synapse_gain_max = 0.3;
    const int n = 4;
    const double eps = 0.05;
    SupervisedTrace unit(n, rule, eps);
    Rng rng(17);
    unit.weights() = random_vector(rng, n, 0.8);
    const double r = -0.21;
    Eigen::VectorXd grad = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd syn = Eigen::VectorXd::Zero(n);
    double power = 0.0;
    double weighted = 0.0;
    for (int t = 0; t < 30; ++t) {
      Eigen::VectorXd x = random_vector(rng, n, 1.0);
      x[t % n] = 0.0;  // a synapse without input this step keeps its power and traces decaying
      const double y = std::tanh(unit.net(x));
      const double slope = 1.0 - y * y;
      unit.accumulate(y, slope, x, x.squaredNorm());
      power = rule.gamma * power + slope * slope * x.squaredNorm();
      const double omega =
          nlms > 0.0 ? 1.0 / (1.0 + eps * power / ((1.0 - rule.gamma) * nlms)) : 1.0;
      double sample = 0.0;
      for (int i = 0; i < n; ++i) {
        const double d = slope * x[i];
        syn[i] = rule.gamma * syn[i] + d * d;
        const double w =
            omega / (1.0 + eps * syn[i] / ((1.0 - rule.gamma) * rule.synapse_gain_max));
        grad[i] = rule.gamma * grad[i] + w * (y - r) * d;
        sample += w * d * d;
      }
      weighted = rule.gamma * weighted + sample;
    }
    EXPECT_LE((unit.trace1() - r * unit.trace2() - grad).norm(), 1e-12 * grad.norm()) << nlms;
    EXPECT_LE((unit.synapse_power() - syn).norm(), 1e-12 * syn.norm());
    EXPECT_NEAR(unit.power(), power, 1e-12 * power);
    EXPECT_NEAR(unit.weighted_power(), weighted, 1e-12 * weighted);
    EXPECT_LT(unit.weighted_power(), unit.power());
    unit.clear();
    EXPECT_EQ(unit.synapse_power().norm(), 0.0);
  }
  // Off (the default): no per-synapse state at all, the rule as before.
  SupervisedTrace plain(3, TraceRule{}, 0.1);
  EXPECT_EQ(plain.synapse_power().size(), 0);
}

// Per-synapse NLMS bounds each synapse's in-flight gain eps P_i^w / (1-gamma) below the bound
// for any step, P_i^w its weighted power (with a constant input x and slope 1, e2_i x_i): at the
// steady state kappa_i = kappa0_i / (1 + kappa0_i / max), kappa0_i = eps x_i^2 / (1-gamma)^2. A
// synapse with 100 times less input keeps nearly its full step where a dense one is cut.
TEST(SupervisedTrace, PerSynapseNlmsBoundsEverySynapsesInFlightGain) {
  for (double eps : {1e-5, 1e-3, 1e-1, 10.0, 1e3}) {
    TraceRule rule;
    rule.gamma = 0.98;
    rule.synapse_gain_max = 1.0;
    SupervisedTrace unit(3, rule, eps);
    const Eigen::Vector3d x(1.0, -0.01, 0.3);
    for (int t = 0; t < 3000; ++t) unit.accumulate(0.0, 1.0, x, x.squaredNorm());
    for (int i = 0; i < 3; ++i) {
      const double kappa0 = eps * x[i] * x[i] / ((1.0 - rule.gamma) * (1.0 - rule.gamma));
      const double kappa = eps / (1.0 - rule.gamma) * unit.trace2()[i] * x[i];
      EXPECT_LT(kappa, rule.synapse_gain_max) << "eps " << eps << " synapse " << i;
      EXPECT_NEAR(kappa, kappa0 / (1.0 + kappa0 / rule.synapse_gain_max), 1e-6 * kappa)
          << "eps " << eps << " synapse " << i;
    }
  }
}

// With one synapse its power is the unit's, so per-synapse NLMS at bound M is the unit's NLMS at
// bound M (a closed form of the rule: omega_1 = omega), bootstrapped or not.
TEST(SupervisedTrace, PerSynapseNlmsOfOneSynapseIsTheUnitsNlms) {
  for (double lambda : {1.0, 0.6}) {
    TraceRule a;
    a.gamma = 0.95;
    a.bootstrap_lambda = lambda;
    a.synapse_gain_max = 0.4;
    TraceRule b = a;
    b.synapse_gain_max = 0.0;
    b.nlms_gain_max = 0.4;
    SupervisedTrace per_synapse(1, a, 0.2);
    SupervisedTrace per_unit(1, b, 0.2);
    Rng rng(23);
    for (int t = 0; t < 50; ++t) {
      const Eigen::VectorXd x = random_vector(rng, 1, 2.0);
      const double y = 0.3 * std::sin(t);
      const double slope = 0.5 + 0.4 * std::cos(t);
      per_synapse.accumulate(y, slope, x, x.squaredNorm());
      per_unit.accumulate(y, slope, x, x.squaredNorm());
    }
    EXPECT_NEAR(per_synapse.trace1()[0], per_unit.trace1()[0],
                1e-14 * std::abs(per_unit.trace1()[0]));
    EXPECT_NEAR(per_synapse.trace2()[0], per_unit.trace2()[0],
                1e-14 * std::abs(per_unit.trace2()[0]));
    EXPECT_NEAR(per_synapse.weighted_power(), per_unit.weighted_power(),
                1e-14 * per_unit.weighted_power());
    EXPECT_NEAR(per_synapse.synapse_power()[0], per_synapse.power(), 1e-14 * per_synapse.power());
    EXPECT_LT(per_unit.weighted_power(), per_unit.power());  // the bound binds: a real test
  }
}

}  // namespace
}  // namespace cac::core
