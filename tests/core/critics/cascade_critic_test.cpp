// Tests of the neural cascade critic: trace identity (complex-step brute force), cascade
// residual targets, the terminal tail on every unit, NLMS on the readout only, DP fixed point on
// an episodic MRP, save/restore, validation. The unit's own rule: supervised_trace_test.
#include "cac/core/critics/cascade_critic.h"

#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include "../mrp_fixture.h"
#include "cac/base/error.h"

namespace cac::core {
namespace {

using cplx = std::complex<double>;

// phi on complex numbers, for complex-step differentiation (analytic on |Re z| < 3).
cplx phi_c(Activation a, cplx z) {
  if (a == Activation::Tanh) return std::tanh(z);
  return 1.2 * z * (27.0 + z * z) / (27.0 + 9.0 * z * z);
}

// Complex-step derivative: d f / d theta_j = Im f(theta + i h e_j) / h, exact to rounding
// (no subtractive cancellation), so it can check the traces to 1e-10 relative.
constexpr double kComplexStep = 1e-30;

struct Recorded {
  std::vector<Eigen::VectorXd> xb;  // [x, bias] per step
};

class TraceIdentity : public ::testing::TestWithParam<Activation> {};

// With zero step sizes the weights are fixed, and after the forward pass at step t
//   e1 - r e2 = d/dtheta  1/2 sum_{i<=t} gamma^(t-i) (y(i) - r)^2
// for every hidden unit (y = h_k, target r = rho) and for the readout (y = V).
TEST_P(TraceIdentity, TracesEqualBruteForceGradientOfDiscountedSquaredError) {
  CascadeCriticParams p;
  p.hidden_units = 4;
  const double gamma = 0.9;
  p.hidden_step = 0.0;
  p.output_step = 0.0;
  p.hidden_init_range = 0.5;  // |z| <= 0.5 * (3 + 0.3) < 3: inside the rational form
  p.trace.bias_input = 0.3;
  p.activation = GetParam();
  const int n = 3;
  Rng rng(7);
  CascadeCritic critic(p, test::per_step(n, gamma), rng);
  Eigen::VectorXd w(p.hidden_units + 1);
  for (int k = 0; k <= p.hidden_units; ++k) w[k] = rng.uniform(-1.0, 1.0);
  critic.set_readout_weights(w);
  const Activation act = p.activation;
  const int steps = 25;
  std::vector<Eigen::VectorXd> xs;
  for (int t = 0; t < steps; ++t) {
    Eigen::VectorXd x(n + 1);
    for (int i = 0; i < n; ++i) x[i] = rng.uniform(-1.0, 1.0);
    x[n] = p.trace.bias_input;
    xs.push_back(x);
    critic.step(std::span<const double>(x.data(), n), rng.uniform(-1.0, 1.0));
  }
  const double r = 0.37;  // any target: the identity holds for every r
  const RowMatrix u = critic.hidden_weights();
  // Hidden units.
  for (int k = 0; k < p.hidden_units; ++k) {
    Eigen::VectorXd grad(n + 1);
    for (int j = 0; j <= n; ++j) {
      cplx loss = 0.0;
      for (int i = 0; i < steps; ++i) {
        cplx z = 0.0;
        for (int m = 0; m <= n; ++m) {
          const cplx um = u(k, m) + (m == j ? cplx(0.0, kComplexStep) : cplx(0.0));
          z += um * xs[static_cast<std::size_t>(i)][m];
        }
        const cplx err = phi_c(act, z) - r;
        loss += 0.5 * std::pow(gamma, steps - 1 - i) * err * err;
      }
      grad[j] = loss.imag() / kComplexStep;
    }
    const Eigen::VectorXd traces =
        (critic.hidden_trace1().row(k) - r * critic.hidden_trace2().row(k)).transpose();
    EXPECT_LE((traces - grad).norm(), 1e-10 * grad.norm()) << "unit " << k;
  }
  // Readout: V(i) = w . [h(i), readout_bias], h(i) recomputed independently.
  Eigen::VectorXd grad(p.hidden_units + 1);
  for (int j = 0; j <= p.hidden_units; ++j) {
    cplx loss = 0.0;
    for (int i = 0; i < steps; ++i) {
      cplx v = 0.0;
      for (int k = 0; k <= p.hidden_units; ++k) {
        const cplx wk = w[k] + (k == j ? cplx(0.0, kComplexStep) : cplx(0.0));
        const double hk = k < p.hidden_units
                              ? activate(act, u.row(k).dot(xs[static_cast<std::size_t>(i)]))
                              : p.readout_bias;
        v += wk * hk;
      }
      const cplx err = v - r;
      loss += 0.5 * std::pow(gamma, steps - 1 - i) * err * err;
    }
    grad[j] = loss.imag() / kComplexStep;
  }
  const Eigen::VectorXd traces = critic.readout_trace1() - r * critic.readout_trace2();
  EXPECT_LE((traces - grad).norm(), 1e-10 * grad.norm());
}

INSTANTIATE_TEST_SUITE_P(Activations, TraceIdentity,
                         ::testing::Values(Activation::RationalTanh, Activation::Tanh));

// One update, checked against the formula: unit k moves by -eps_h (e1_k - rho_k e2_k) with
// rho_k = target - sum_{j<k} h_j (h of the last forward), the readout by -eps_o (e1 - target e2).
TEST(CascadeCritic, HiddenUnitKIsTrainedTowardRewardMinusEarlierUnits) {
  CascadeCriticParams p;
  p.hidden_units = 5;
  const double gamma = 0.95;
  p.hidden_step = 0.01;
  p.output_step = 0.02;
  p.trace.ridge = 0.5;
  p.hidden_init_range = 0.8;
  p.trace.bias_input = 1.0;
  p.trace.reward_units = true;
  const int n = 2;
  Rng rng(11);
  CascadeCritic critic(p, test::per_step(n, gamma), rng);
  for (int t = 0; t < 6; ++t) {
    const double x[n] = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    critic.step(x, t == 3 ? -1.0 : 0.0);
  }
  const RowMatrix u0 = critic.hidden_weights();
  const Eigen::VectorXd w0 = critic.readout_weights();
  const RowMatrix e1 = critic.hidden_trace1();
  const RowMatrix e2 = critic.hidden_trace2();
  const Eigen::VectorXd o1 = critic.readout_trace1();
  const Eigen::VectorXd o2 = critic.readout_trace2();
  const Eigen::VectorXd h = critic.hidden_outputs();
  const double reward = 0.7;
  const double target = reward / (1.0 - gamma);  // reward units
  const double x[n] = {0.1, -0.2};
  critic.step(x, reward);
  double before = 0.0;
  for (int k = 0; k < p.hidden_units; ++k) {
    const double rho = target - before;
    before += h[k];
    const Eigen::RowVectorXd expected = (1.0 - p.hidden_step * p.trace.ridge) * u0.row(k) -
                                        p.hidden_step * (e1.row(k) - rho * e2.row(k));
    EXPECT_LE((critic.hidden_weights().row(k) - expected).norm(), 1e-13) << "unit " << k;
    if (k > 0) {  // and it is not the plain reward target
      const Eigen::RowVectorXd plain = (1.0 - p.hidden_step * p.trace.ridge) * u0.row(k) -
                                       p.hidden_step * (e1.row(k) - target * e2.row(k));
      EXPECT_GT((critic.hidden_weights().row(k) - plain).norm(), 1e-6) << "unit " << k;
    }
  }
  const Eigen::VectorXd w_expected =
      (1.0 - p.output_step * p.trace.ridge) * w0 - p.output_step * (o1 - target * o2);
  EXPECT_LE((critic.readout_weights() - w_expected).norm(), 1e-12);
}

// terminate(r): the update with r, then theta -= eps gamma/(1-gamma) e1 for every unit, traces
// cleared, V = 0. truncate(): traces cleared, weights and V unchanged.
TEST(CascadeCritic, TerminalTailAndTruncation) {
  CascadeCriticParams p;
  p.hidden_units = 3;
  const double gamma = 0.9;
  p.hidden_step = 0.01;
  p.output_step = 0.05;
  p.hidden_init_range = 0.5;
  Rng rng(3);
  CascadeCritic critic(p, test::per_step(2, gamma), rng);
  CascadeCritic twin = critic;
  const double x[2] = {0.5, -0.5};
  critic.step(x, 0.0);
  twin.step(x, 0.0);
  critic.step(x, 0.2);
  twin.step(x, 0.2);
  // Twin: the update with r only (step on a copy, then read its weights before the forward
  // changes nothing but traces and outputs).
  CascadeCritic probe = twin;
  probe.set_step_sizes(p.hidden_step, p.output_step);
  probe.step(x, -1.0);  // learns with r = -1 using the same traces as critic.terminate(-1)
  const double tail = gamma / (1.0 - gamma);
  const RowMatrix u_expected = probe.hidden_weights() - p.hidden_step * tail * twin.hidden_trace1();
  const Eigen::VectorXd w_expected =
      probe.readout_weights() - p.output_step * tail * twin.readout_trace1();
  critic.terminate(-1.0);
  EXPECT_LE((critic.hidden_weights() - u_expected).norm(), 1e-14);
  EXPECT_LE((critic.readout_weights() - w_expected).norm(), 1e-14);
  EXPECT_EQ(critic.value(), 0.0);
  EXPECT_EQ(critic.hidden_trace1().norm() + critic.readout_trace2().norm(), 0.0);

  const double v = twin.step(x, 0.1);
  const RowMatrix u = twin.hidden_weights();
  twin.truncate();
  EXPECT_EQ(twin.value(), v);
  EXPECT_EQ((twin.hidden_weights() - u).norm(), 0.0);
  EXPECT_EQ(twin.hidden_trace2().norm() + twin.readout_trace1().norm(), 0.0);
}

// With tail_gain_max = 0 (the default) or a bound that is never reached, the tail is exactly
// the first-order tail of TerminalTailAndTruncation: bit-identical weights.
TEST(CascadeCritic, TailBoundOffOrInactiveIsTheFirstOrderTail) {
  CascadeCriticParams p;
  p.hidden_units = 3;
  const double gamma = 0.9;
  p.hidden_step = 0.01;
  p.output_step = 0.05;
  p.hidden_init_range = 0.5;
  EXPECT_EQ(p.trace.tail_gain_max, 0.0);
  CascadeCriticParams q = p;
  q.trace.tail_gain_max = 1e300;
  Rng r1(3);
  Rng r2(3);
  CascadeCritic a(p, test::per_step(2, gamma), r1);
  CascadeCritic b(q, test::per_step(2, gamma), r2);
  const double x[2] = {0.5, -0.5};
  for (int ep = 0; ep < 3; ++ep) {
    for (int t = 0; t < 7; ++t) {
      EXPECT_EQ(a.step(x, 0.1 * t), b.step(x, 0.1 * t));
    }
    a.terminate(-1.0);
    b.terminate(-1.0);
    EXPECT_EQ((a.hidden_weights() - b.hidden_weights()).norm(), 0.0);
    EXPECT_EQ((a.readout_weights() - b.readout_weights()).norm(), 0.0);
  }
}

// On the episodic MRP with one-hot inputs and H = 7 >= 4 states, the readout's span contains
// every tabular function, so the fixed point of V is exactly the normalized discounted return
// (1-gamma) W(s) from DP. The constant inputs are 0 here (bias_input, readout_bias): a shared
// bias term makes the random features nearly collinear and convergence much slower. Steps
// decrease as 1/(1 + n/n0) and the second half of the run is averaged; what remains is
// stochastic-approximation noise and the slow modes of the ill-conditioned readout (the
// hidden features drift while it converges). Measured max error over seeds 5-10: 0.0054-0.0092
// (0.0012-0.004 at 150k episodes). Tolerance 0.015 against values 0.11-0.21. Without the
// terminal tail the fixed point is wrong by more than 0.05 (V -> average of the remaining
// episode rewards instead of the discounted return).
TEST(CascadeCritic, ConvergesToDynamicProgrammingReturnOnEpisodicMrp) {
  const test::Mrp mrp;
  // {terminal_tail, tail_gain_max, readout_gain_max}. The bounded tail and the NLMS readout
  // must keep the fixed point: the tail bound binds early (gain up to ~7 at the initial steps)
  // and not once the steps have decayed; the NLMS weights depend on the past only.
  struct Case {
    bool tail;
    double tail_gain_max;
    double readout_gain_max;
  };
  for (const Case c : {Case{true, 0.0, 0.0}, Case{false, 0.0, 0.0}, Case{true, 1.0, 0.0},
                       Case{true, 1.0, 1.0}, Case{true, 0.0, 1.0}}) {
    CascadeCriticParams p;
    const double gamma = 0.8;
    p.hidden_units = 7;
    p.hidden_init_range = 1.0;
    p.trace.bias_input = 0.0;
    p.readout_bias = 0.0;
    p.activation = Activation::Tanh;
    p.trace.terminal_tail = c.tail;
    p.trace.tail_gain_max = c.tail_gain_max;
    p.trace.readout_gain_max = c.readout_gain_max;
    const double eps_h = 0.01;
    const double eps_o = 0.05;
    p.hidden_step = eps_h;
    p.output_step = eps_o;
    Rng rng(5);
    CascadeCritic critic(p, test::per_step(test::Mrp::kStates, gamma), rng);
    const auto v = test::train_on_mrp(
        critic, mrp, 40000, 2000.0, [&](double f) { critic.set_step_sizes(eps_h * f, eps_o * f); },
        rng);
    const Eigen::Vector4d expected = mrp.normalized_return(gamma);
    const double err = (v - expected).cwiseAbs().maxCoeff();
    if (c.tail) {
      EXPECT_LT(err, 0.015) << "tail_gain_max " << c.tail_gain_max << " readout_gain_max "
                            << c.readout_gain_max << ": got " << v.transpose() << " expected "
                            << expected.transpose();
    } else {
      EXPECT_GT(err, 0.05) << "without the tail the fixed point should be wrong: " << v.transpose();
    }
  }
}

// Bootstrapped cascade (docs/learner.md §1.1). (1) Frozen hidden units (hidden_step 0): the
// readout is a linear unit on [h(s), readout_bias] bootstrapping on its own V, so its fixed
// point is linear TD(lambda)'s on those features (one hidden unit: two features for four
// states, so the fixed point depends on lambda; checked). (2) Learning hidden units on one-hot
// inputs, H + 1 features for 4 states: the readout's fixed point is the DP value for every
// lambda (each unit's target is the readout's lambda-return, whose expectation at V = DP
// value is the DP value).
TEST(CascadeCritic, BootstrappedFixedPointIsTdLambdas) {
  const test::Mrp mrp;
  const double gamma = 0.8;
  // One frozen hidden unit whose outputs alias the four states (the feature of the linear
  // critic's test), no readout bias: the TD(lambda) fixed points differ by lambda (checked).
  const std::array<double, test::Mrp::kStates> feature = {0.9, 0.45, 0.0, 0.45};
  for (double lambda : {0.0, 0.5, 1.0}) {
    CascadeCriticParams p;
    p.hidden_units = 1;
    p.trace.bias_input = 0.0;
    p.readout_bias = 0.0;
    p.readout_init_first = 0.0;
    p.activation = Activation::Tanh;
    p.trace.bootstrap_lambda = lambda;
    p.hidden_step = 0.0;
    const double eps_o = 0.05;
    p.output_step = eps_o;
    Rng rng(21);
    CascadeCritic critic(p, test::per_step(test::Mrp::kStates, gamma), rng);
    RowMatrix u = RowMatrix::Zero(1, test::Mrp::kStates + 1);
    Eigen::MatrixXd phi(test::Mrp::kStates, 1);
    for (int s = 0; s < test::Mrp::kStates; ++s) {
      u(0, s) = std::atanh(feature[static_cast<std::size_t>(s)]);
      phi(s, 0) = std::tanh(u(0, s));
    }
    critic.set_hidden_weights(u);
    const Eigen::Vector4d expected = mrp.td_lambda_fixed_point(phi, gamma, lambda);
    const double spread =
        (mrp.td_lambda_fixed_point(phi, gamma, 0.0) - mrp.td_lambda_fixed_point(phi, gamma, 1.0))
            .cwiseAbs()
            .maxCoeff();
    ASSERT_GT(spread, 0.05) << "features too close to tabular for the test to mean anything";
    const auto v = test::train_on_mrp(
        critic, mrp, 40000, 2000.0, [&](double f) { critic.set_step_sizes(0.0, eps_o * f); }, rng);
    EXPECT_LT((v - expected).cwiseAbs().maxCoeff(), 0.01)
        << "frozen, lambda " << lambda << ": got " << v.transpose() << " TD(lambda) "
        << expected.transpose();
  }
  for (double lambda : {0.0, 0.5}) {
    CascadeCriticParams p;
    p.hidden_units = 7;
    p.hidden_init_range = 1.0;
    p.trace.bias_input = 0.0;
    p.readout_bias = 0.0;
    p.activation = Activation::Tanh;
    p.trace.bootstrap_lambda = lambda;
    const double eps_h = 0.01;
    const double eps_o = 0.05;
    p.hidden_step = eps_h;
    p.output_step = eps_o;
    Rng rng(5);
    CascadeCritic critic(p, test::per_step(test::Mrp::kStates, gamma), rng);
    const auto v = test::train_on_mrp(
        critic, mrp, 40000, 2000.0, [&](double f) { critic.set_step_sizes(eps_h * f, eps_o * f); },
        rng);
    const Eigen::Vector4d expected = mrp.normalized_return(gamma);
    EXPECT_LT((v - expected).cwiseAbs().maxCoeff(), 0.015)
        << "lambda " << lambda << ": got " << v.transpose() << " expected " << expected.transpose();
  }
}

// readout_gain_max weights the readout's samples only (the hidden units are not NLMS units).
TEST(CascadeCritic, NlmsWeightsOnlyTheReadout) {
  CascadeCriticParams p;
  p.hidden_units = 3;
  p.output_step = 0.5;
  p.hidden_step = 0.5;
  p.hidden_init_range = 1.0;
  p.trace.readout_gain_max = 1.0;
  Rng rng(4);
  CascadeCritic critic(p, test::per_step(2), rng);
  const double x[2] = {0.3, -0.2};
  for (int t = 0; t < 50; ++t) critic.step(x, 0.0);
  EXPECT_LT(critic.readout_weighted_power(), critic.readout_power());
  for (int k = 0; k < p.hidden_units; ++k) {
    EXPECT_EQ(critic.hidden_unit(k).weighted_power(), critic.hidden_unit(k).power()) << k;
  }
}

TEST(CascadeCritic, RewardUnitsScaleTheTarget) {
  CascadeCriticParams p;
  p.trace.reward_units = true;
  const double gamma = 0.98;
  Rng rng(1);
  CascadeCritic c(p, test::per_step(4, gamma), rng);
  EXPECT_DOUBLE_EQ(c.target_scale(), 1.0 / (1.0 - 0.98));
  p.trace.reward_units = false;
  CascadeCritic d(p, test::per_step(4, gamma), rng);
  EXPECT_EQ(d.target_scale(), 1.0);
}

TEST(CascadeCritic, InitialisationFollowsParams) {
  CascadeCriticParams p;  // reference two-cue defaults
  Rng rng(9);
  CascadeCritic c(p, test::per_step(4), rng);
  EXPECT_EQ(c.hidden_weights().rows(), 7);
  EXPECT_EQ(c.hidden_weights().cols(), 5);
  EXPECT_LE(c.hidden_weights().cwiseAbs().maxCoeff(), p.hidden_init_range);
  EXPECT_GT(c.hidden_weights().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(c.readout_weights()[0], 1.0);
  EXPECT_EQ(c.readout_weights().tail(7).norm(), 0.0);
  // Before learning V = h_1.
  const double x[4] = {1.0, 0.0, 0.5, 0.0};
  const double v = c.step(x, 0.0);
  EXPECT_EQ(v, c.hidden_outputs()[0]);
  EXPECT_EQ(c.predict(x), v);
}

TEST(CascadeCritic, JsonRoundTripResumesExactly) {
  CascadeCriticParams p;
  p.hidden_step = 0.01;
  p.output_step = 0.01;
  p.hidden_init_range = 0.5;
  Rng rng(2);
  CascadeCritic a(p, test::per_step(3), rng);
  const double x[3] = {0.3, -0.1, 0.8};
  for (int t = 0; t < 5; ++t) a.step(x, t * 0.1);
  Rng other(99);
  CascadeCritic b(p, test::per_step(3), other);
  b.from_json(nlohmann::json::parse(a.to_json().dump()));
  for (int t = 0; t < 5; ++t) EXPECT_EQ(a.step(x, 0.2), b.step(x, 0.2));
  EXPECT_EQ((a.hidden_weights() - b.hidden_weights()).norm(), 0.0);

  CascadeCritic wrong(p, test::per_step(2), other);
  EXPECT_THROW(wrong.from_json(a.to_json()), UsageError);
  nlohmann::json bad = a.to_json();
  bad["readout"]["weights"].erase(0);
  try {
    b.from_json(bad);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("readout: field 'weights'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(a.to_json(), b.to_json());  // a refused file changes nothing
}

// 0.2.0 saved a cascade as matrices gathered over its units: such a file loads into the same
// state, and the critic continues exactly as the one that wrote it.
TEST(CascadeCritic, TheLayoutOfVersion1LoadsIntoTheSameState) {
  CascadeCriticParams p;
  p.hidden_step = 0.01;
  p.output_step = 0.02;
  p.hidden_units = 3;
  p.trace.readout_gain_max = 2.0;
  Rng rng(5);
  CascadeCritic a(p, test::per_step(2), rng);
  const double x[2] = {0.4, -0.7};
  for (int t = 0; t < 7; ++t) a.step(x, t == 3 ? 1.0 : 0.0);
  const nlohmann::json now = a.to_json();
  const nlohmann::json v1 = {{"kind", "cascade"},
                             {"n_inputs", 2},
                             {"hidden_units", 3},
                             {"hidden_step", a.hidden_step()},
                             {"output_step", a.output_step()},
                             {"hidden_weights", matrix_to_json(a.hidden_weights())},
                             {"readout_weights", vector_to_json(a.readout_weights())},
                             {"traces",
                              {{"hidden_e1", matrix_to_json(a.hidden_trace1())},
                               {"hidden_e2", matrix_to_json(a.hidden_trace2())},
                               {"readout_e1", vector_to_json(a.readout_trace1())},
                               {"readout_e2", vector_to_json(a.readout_trace2())},
                               {"hidden_power", vector_to_json(a.hidden_power())},
                               {"readout_power", a.readout_power()},
                               {"readout_weighted_power", a.readout_weighted_power()}}},
                             {"last", now["last"]}};
  Rng other(6);
  CascadeCritic b(p, test::per_step(2), other);
  b.from_json(nlohmann::json::parse(v1.dump()));
  EXPECT_EQ(b.to_json(), now);
  for (int t = 0; t < 5; ++t) EXPECT_EQ(a.step(x, 0.5), b.step(x, 0.5)) << t;
}

TEST(CascadeCritic, ValidationNamesTheField) {
  auto message = [](const CascadeCriticParams& p) {
    try {
      p.validate("critic.");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CascadeCriticParams p;
  EXPECT_EQ(message(p), "");
  p.hidden_units = 0;
  EXPECT_NE(message(p).find("critic.hidden_units"), std::string::npos);
  p = {};
  p.hidden_step = -1.0;
  EXPECT_NE(message(p).find("critic.hidden_step"), std::string::npos);
  p = {};
  p.trace.tail_gain_max = -1.0;
  EXPECT_NE(message(p).find("critic.tail_gain_max"), std::string::npos);
  p = {};
  p.trace.readout_gain_max = -1.0;
  EXPECT_NE(message(p).find("critic.readout_gain_max"), std::string::npos);
  Rng rng(1);
  EXPECT_THROW(CascadeCritic(p, test::per_step(3), rng), UsageError);
  p = {};
  p.trace.step_rule = StepRule::DtScaled;  // needs a clock
  EXPECT_THROW(CascadeCritic(p, test::per_step(3), rng), UsageError);
  try {  // the discount is the setup's, checked by every critic
    CascadeCritic(CascadeCriticParams{}, test::per_step(3, 1.0), rng);
    ADD_FAILURE() << "gamma 1 accepted";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "cascade critic: the discount gamma must be in (0, 1), got 1");
  }
}

TEST(CascadeCritic, WrongInputSizeIsRejected) {
  CascadeCriticParams p;
  Rng rng(1);
  CascadeCritic c(p, test::per_step(3), rng);
  const double x[2] = {0.0, 0.0};
  EXPECT_THROW(c.step(x, 0.0), RuntimeFailure);
}

// Lambda per unit (issue 31, candidate (v)): hidden unit k of H bootstraps with lambda_k =
// lambda^(ratio^(k/(H-1))), so its trace decays by gamma lambda_k and its target mixes V(t) at
// a_k = gamma (1 - lambda_k) / (1 - gamma); the readout keeps lambda. Ratio 1 is one lambda for
// every unit, bit for bit. The per-step lambda of an agent, lambda_ref^(dt/dt_ref), gives the
// same unit lambdas as converting each unit's (the power commutes).
TEST(CascadeCritic, LambdaPerUnitSpreadsTheBootstrapRates) {
  CascadeCriticParams p;
  p.hidden_units = 5;
  const double gamma = 0.9;
  p.trace.bootstrap_lambda = 0.8;
  for (double ratio : {1.0, 10.0, 0.1}) {
    p.bootstrap_unit_ratio = ratio;
    Rng rng(3);
    const CascadeCritic c(p, test::per_step(2, gamma), rng);
    EXPECT_EQ(c.readout().trace_decay(), gamma * 0.8);
    for (int k = 0; k < p.hidden_units; ++k) {
      const double lk = std::pow(0.8, std::pow(ratio, k / 4.0));
      EXPECT_NEAR(c.hidden_unit(k).trace_decay(), gamma * lk, 1e-15) << ratio << " " << k;
      EXPECT_NEAR(c.hidden_unit(k).bootstrap_weight(), gamma * (1.0 - lk) / (1.0 - gamma), 1e-13)
          << ratio << " " << k;
      if (ratio == 1.0) {
        EXPECT_EQ(c.hidden_unit(k).trace_decay(), c.readout().trace_decay());
        EXPECT_EQ(c.hidden_unit(k).bootstrap_weight(), c.readout().bootstrap_weight());
      }
    }
    // The last unit's bootstrap rate is ratio times the first's.
    EXPECT_NEAR(std::log(p.unit_lambda(0.8, 4)) / std::log(p.unit_lambda(0.8, 0)), ratio, 1e-12);
    const double e = 0.5;  // dt / dt_ref
    for (int k = 0; k < p.hidden_units; ++k) {
      EXPECT_NEAR(p.unit_lambda(std::pow(0.8, e), k), std::pow(p.unit_lambda(0.8, k), e), 1e-14)
          << k;
    }
  }
  p.bootstrap_unit_ratio = 0.0;
  EXPECT_THROW(p.validate("critic."), UsageError);
}

// A lambda per unit and per-synapse NLMS keep the cascade's fixed point on one-hot inputs: the
// DP value (each unit's target is a lambda_k-return of the readout's V, whose expectation at
// V = DP value is the DP value, and the per-synapse weights depend on the past only).
TEST(CascadeCritic, LambdaPerUnitAndPerSynapseNlmsKeepTheDpFixedPoint) {
  const test::Mrp mrp;
  struct Case {
    double lambda, ratio, synapse;
  };
  for (const Case c :
       {Case{0.5, 10.0, 0.0}, Case{0.5, 0.1, 0.0}, Case{1.0, 1.0, 1.0}, Case{0.5, 10.0, 1.0}}) {
    CascadeCriticParams p;
    const double gamma = 0.8;
    p.hidden_units = 7;
    p.hidden_init_range = 1.0;
    p.trace.bias_input = 0.0;
    p.readout_bias = 0.0;
    p.activation = Activation::Tanh;
    p.trace.bootstrap_lambda = c.lambda;
    p.bootstrap_unit_ratio = c.ratio;
    p.trace.synapse_gain_max = c.synapse;
    const double eps_h = 0.01;
    const double eps_o = 0.05;
    p.hidden_step = eps_h;
    p.output_step = eps_o;
    Rng rng(5);
    CascadeCritic critic(p, test::per_step(test::Mrp::kStates, gamma), rng);
    const auto v = test::train_on_mrp(
        critic, mrp, 40000, 2000.0, [&](double f) { critic.set_step_sizes(eps_h * f, eps_o * f); },
        rng);
    const Eigen::Vector4d expected = mrp.normalized_return(gamma);
    EXPECT_LT((v - expected).cwiseAbs().maxCoeff(), 0.015)
        << "lambda " << c.lambda << " ratio " << c.ratio << " synapse " << c.synapse << ": got "
        << v.transpose() << " expected " << expected.transpose();
  }
}

// With per-synapse NLMS every unit's saved state holds its synapse powers, so a restored
// critic continues bit for bit; a negative power is refused naming the field; without it the
// state has no such field (every other critic's files are unchanged).
TEST(CascadeCritic, PerSynapsePowersRoundTrip) {
  CascadeCriticParams p;
  p.hidden_step = 0.5;
  p.output_step = 0.5;
  p.hidden_init_range = 0.5;
  p.trace.synapse_gain_max = 0.5;
  Rng rng(2);
  CascadeCritic a(p, test::per_step(3), rng);
  const double x[3] = {0.3, -0.1, 0.8};
  for (int t = 0; t < 5; ++t) a.step(x, t * 0.1);
  EXPECT_GT(a.readout().synapse_power().norm(), 0.0);
  Rng other(99);
  CascadeCritic b(p, test::per_step(3), other);
  b.from_json(nlohmann::json::parse(a.to_json().dump()));
  for (int t = 0; t < 5; ++t) EXPECT_EQ(a.step(x, 0.2), b.step(x, 0.2));
  nlohmann::json bad = a.to_json();
  bad["readout"]["synapse_power"][0] = -1.0;
  try {
    b.from_json(bad);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("synapse_power"), std::string::npos) << e.what();
  }
  p.trace.synapse_gain_max = 0.0;
  Rng rng2(2);
  const CascadeCritic plain(p, test::per_step(3), rng2);
  EXPECT_FALSE(plain.to_json()["readout"].contains("synapse_power"));
}

}  // namespace
}  // namespace cac::core
