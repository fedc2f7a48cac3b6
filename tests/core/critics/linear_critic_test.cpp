// Tests of the linear critic: trace identity, the DP fixed point on the episodic MRP (also
// with the NLMS weighting it shares with the cascade readout), tail, save/restore.
#include "cac/core/critics/linear_critic.h"
#include "cac/core/json_eigen.h"

#include <array>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "../mrp_fixture.h"
#include "cac/base/error.h"

namespace cac::core {
namespace {

// With step 0: e1 - r e2 = sum_i gamma^(t-i) (w.xb(i) - r) xb(i), the exact gradient of
// 1/2 sum_i gamma^(t-i) (y(i) - r)^2 (computed here by direct summation; y is linear in w).
TEST(LinearCritic, TracesEqualGradientOfDiscountedSquaredError) {
  LinearCriticParams p;
  const double gamma = 0.93;
  p.output_step = 0.0;
  p.trace.bias_input = 0.5;
  const int n = 3;
  LinearCritic c(p, test::per_step(n, gamma));
  Rng rng(4);
  Eigen::VectorXd w(n + 1);
  for (int i = 0; i <= n; ++i) w[i] = rng.uniform(-1, 1);
  c.set_weights(w);
  std::vector<Eigen::VectorXd> xs;
  const int steps = 30;
  for (int t = 0; t < steps; ++t) {
    Eigen::VectorXd xb(n + 1);
    for (int i = 0; i < n; ++i) xb[i] = rng.uniform(-2, 2);
    xb[n] = p.trace.bias_input;
    xs.push_back(xb);
    c.step(std::span<const double>(xb.data(), n), rng.normal());
  }
  const double r = -0.6;
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(n + 1);
  for (int i = 0; i < steps; ++i) {
    const auto& xb = xs[static_cast<std::size_t>(i)];
    grad += std::pow(gamma, steps - 1 - i) * (w.dot(xb) - r) * xb;
  }
  EXPECT_LE((c.trace1() - r * c.trace2() - grad).norm(), 1e-10 * grad.norm());
}

// Tabular fixed point, in normalized and in reward units: a linear unit on one-hot inputs
// represents any value table, so decreasing steps and averaging converge to (1-gamma) W(s)
// (or W(s) in reward units). Tolerance 0.01 (normalized, values ~0.1) for the same reasons
// as the cascade test; reward-unit values are 1/(1-gamma) = 5x larger, tolerance scaled.
TEST(LinearCritic, ConvergesToDynamicProgrammingReturnOnEpisodicMrp) {
  const test::Mrp mrp;
  // {reward_units, readout_gain_max, synapse_gain_max}: each NLMS weights samples by their past
  // only, so the (tabular) fixed point stays.
  for (const auto& [reward_units, nlms, synapse] : std::vector<std::tuple<bool, double, double>>{
           {false, 0.0, 0.0}, {true, 0.0, 0.0}, {false, 1.0, 0.0}, {false, 0.0, 1.0}}) {
    LinearCriticParams p;
    p.trace.synapse_gain_max = synapse;
    const double gamma = 0.8;
    p.trace.bias_input = 0.0;  // purely tabular
    p.trace.reward_units = reward_units;
    p.trace.readout_gain_max = nlms;  // a per-sample weight from the past only: same fixed point
    const double eps = reward_units ? 0.01 : 0.05;
    p.output_step = eps;
    LinearCritic c(p, test::per_step(test::Mrp::kStates, gamma));
    Rng rng(8);
    const auto v = test::train_on_mrp(
        c, mrp, 40000, 2000.0, [&](double f) { c.set_step_sizes(0.0, eps * f); }, rng);
    const double scale = reward_units ? 1.0 / (1.0 - gamma) : 1.0;
    const Eigen::Vector4d expected = scale * mrp.normalized_return(gamma);
    EXPECT_LT((v - expected).cwiseAbs().maxCoeff(), 0.01 * scale)
        << "got " << v.transpose() << " expected " << expected.transpose();
  }
}

// Bootstrapped (docs/learner.md §1.1): on one-hot inputs the fixed point is the DP value for
// every lambda; on an aliased feature (one input x(s) for four states) it is linear
// TD(lambda)'s, which differs by lambda (the precondition is checked: the three fixed points
// are > 0.05 apart, five times the tolerance).
TEST(LinearCritic, BootstrappedFixedPointIsTdLambdas) {
  const test::Mrp mrp;
  const double gamma = 0.8;
  const std::vector<double> lambdas = {0.0, 0.5, 1.0};
  const std::array<double, test::Mrp::kStates> feature = {1.0, 0.5, 0.0, 0.5};
  auto aliased = [&](int s) { return std::array<double, 1>{feature[static_cast<std::size_t>(s)]}; };
  Eigen::MatrixXd phi(test::Mrp::kStates, 1);
  for (int s = 0; s < test::Mrp::kStates; ++s) phi(s, 0) = feature[static_cast<std::size_t>(s)];
  std::vector<Eigen::Vector4d> fixed;
  for (double lambda : lambdas) fixed.push_back(mrp.td_lambda_fixed_point(phi, gamma, lambda));
  ASSERT_GT((fixed[0] - fixed[1]).cwiseAbs().maxCoeff(), 0.05);
  ASSERT_GT((fixed[1] - fixed[2]).cwiseAbs().maxCoeff(), 0.05);
  for (std::size_t i = 0; i < lambdas.size(); ++i) {
    LinearCriticParams p;
    p.trace.bias_input = 0.0;
    p.trace.bootstrap_lambda = lambdas[i];
    const double eps = 0.05;
    p.output_step = eps;
    {
      LinearCritic tabular(p, test::per_step(test::Mrp::kStates, gamma));
      Rng rng(11);
      const auto v = test::train_on_mrp(
          tabular, mrp, 40000, 2000.0, [&](double f) { tabular.set_step_sizes(0.0, eps * f); },
          rng);
      const Eigen::Vector4d expected = mrp.normalized_return(gamma);
      EXPECT_LT((v - expected).cwiseAbs().maxCoeff(), 0.01)
          << "lambda " << lambdas[i] << ": got " << v.transpose() << " expected "
          << expected.transpose();
    }
    LinearCritic c(p, test::per_step(1, gamma));
    Rng rng(12);
    const auto v = test::train_on_mrp_features(
        c, mrp, 40000, 2000.0, [&](double f) { c.set_step_sizes(0.0, eps * f); }, rng, aliased);
    EXPECT_LT((v - fixed[i]).cwiseAbs().maxCoeff(), 0.01)
        << "lambda " << lambdas[i] << ": got " << v.transpose() << " TD(lambda) "
        << fixed[i].transpose();
  }
}

TEST(LinearCritic, TerminateAppliesTailAndZeroesValue) {
  LinearCriticParams p;
  const double gamma = 0.9;
  p.output_step = 0.1;
  p.trace.bias_input = 1.0;
  LinearCritic c(p, test::per_step(1, gamma));
  Eigen::VectorXd w(2);
  w << 0.5, 0.2;
  c.set_weights(w);
  const double x[1] = {1.0};
  const double v = c.step(x, 0.0);
  EXPECT_DOUBLE_EQ(v, 0.7);
  c.terminate(-1.0);
  // Update with r=-1: w -= 0.1*(v*xb - (-1)*xb) = w - 0.17*xb; then tail w -= 0.1*9*v*xb.
  const Eigen::Vector2d xb(1.0, 1.0);
  const Eigen::Vector2d expected = w - 0.1 * (0.7 + 1.0) * xb - 0.1 * 9.0 * 0.7 * xb;
  EXPECT_LE((c.weights() - expected).norm(), 1e-14);
  EXPECT_EQ(c.value(), 0.0);
  EXPECT_EQ(c.trace1().norm(), 0.0);
}

TEST(LinearCritic, JsonRoundTrip) {
  LinearCriticParams p;
  p.output_step = 0.05;
  LinearCritic a(p, test::per_step(2));
  const double x[2] = {0.4, 1.0};
  for (int t = 0; t < 4; ++t) a.step(x, 1.0);
  LinearCritic b(p, test::per_step(2));
  b.from_json(nlohmann::json::parse(a.to_json().dump()));
  EXPECT_EQ(a.step(x, 0.5), b.step(x, 0.5));
  LinearCritic c3(p, test::per_step(3));
  EXPECT_THROW(c3.from_json(a.to_json()), UsageError);
  // The layout of version 1 (0.2.0): the unit's fields at the top; and from before NLMS came
  // to the linear critic, no weighted power: it is the power.
  const nlohmann::json now = a.to_json();
  const nlohmann::json v1 = {{"kind", "linear"},
                             {"n_inputs", 2},
                             {"output_step", a.unit().step()},
                             {"weights", vector_to_json(a.weights())},
                             {"traces",
                              {{"e1", vector_to_json(a.trace1())},
                               {"e2", vector_to_json(a.trace2())},
                               {"power", a.power()}}},
                             {"last", now["last"]}};
  LinearCritic d(p, test::per_step(2));
  d.from_json(v1);
  EXPECT_EQ(d.unit().weighted_power(), a.power());
  EXPECT_EQ(d.step(x, 0.5), a.step(x, 0.5));
  EXPECT_FALSE(now["unit"].contains("synapse_power"));
  // Per-synapse NLMS: its powers are saved and restored; a negative one is refused.
  p.trace.synapse_gain_max = 0.5;
  LinearCritic s1(p, test::per_step(2));
  for (int t = 0; t < 4; ++t) s1.step(x, 1.0);
  LinearCritic s2(p, test::per_step(2));
  s2.from_json(nlohmann::json::parse(s1.to_json().dump()));
  EXPECT_EQ(s1.step(x, 0.5), s2.step(x, 0.5));
  EXPECT_EQ(s1.unit().synapse_power(), s2.unit().synapse_power());
  nlohmann::json neg = s1.to_json();
  neg["unit"]["synapse_power"][1] = -0.5;
  EXPECT_THROW(s2.from_json(neg), UsageError);
}

}  // namespace
}  // namespace cac::core
