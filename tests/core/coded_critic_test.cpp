// Tests of the coded critic: its code against the normalized Gaussian grid's closed form, the
// identity with its inner critic run on the code, TD(lambda)'s fixed point on an aliasing code,
// the save round trip and the refusal of bad params.
#include "core/coded_critic.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.h"
#include "core/agent.h"
#include "core/agent_config.h"
#include "core/cascade_critic.h"
#include "core/linear_critic.h"
#include "mrp_fixture.h"

namespace cac::core {
namespace {

// The normalized 1-D activations of n centres over +-range (width = spacing) at v.
std::vector<double> axis_code(double v, int n, double range) {
  const double spacing = 2.0 * range / (n - 1);
  std::vector<double> g(static_cast<std::size_t>(n));
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double c = (k - 0.5 * (n - 1)) * spacing;
    g[static_cast<std::size_t>(k)] = std::exp(-(v - c) * (v - c) / (2.0 * spacing * spacing));
    sum += g[static_cast<std::size_t>(k)];
  }
  for (double& x : g) x /= sum;
  return g;
}

CascadeCriticParams inner_params() {
  CascadeCriticParams p;
  p.gamma = 0.95;
  p.output_step = 0.01;
  p.hidden_step = 0.003;
  p.reward_units = true;
  p.bias_input = 0.0;
  p.hidden_init_range = 1.0;
  p.bootstrap_lambda = 0.7;
  return p;
}

TEST(CodedCritic, PairsCodeIsTheProductOfNormalizedAxisCodesPerPair) {
  CodedCriticParams code;
  code.centres = 5;
  code.range = 2.0;
  Rng rng(1);
  CodedCritic c(code, inner_params(), 4, rng);
  ASSERT_EQ(c.code_units(), 2 * 25);
  const std::vector<double> x = {0.3, -1.1, 2.5, 0.05};
  std::vector<double> out(50);
  c.encode(x, out);
  for (int pair = 0; pair < 2; ++pair) {
    const auto a = axis_code(x[2 * pair], 5, 2.0);
    const auto b = axis_code(x[2 * pair + 1], 5, 2.0);
    double sum = 0.0;
    for (int j = 0; j < 5; ++j) {
      for (int i = 0; i < 5; ++i) {  // the pair's first axis varies fastest
        const double got = out[static_cast<std::size_t>(25 * pair + 5 * j + i)];
        EXPECT_NEAR(got, a[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(j)], 1e-15);
        sum += got;
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
  }
  // An odd axis count: the last axis gets a 1-D grid of its own; full: one grid of n^d.
  CodedCritic odd(code, inner_params(), 3, rng);
  EXPECT_EQ(odd.code_units(), 25 + 5);
  code.layout = CriticCodeLayout::Full;
  CodedCritic full(code, inner_params(), 3, rng);
  EXPECT_EQ(full.code_units(), 125);
}

// The coded critic is its inner critic on the code, with the steps times step_gain: the same
// values bit for bit through steps, a failure and a time-out.
TEST(CodedCritic, IsTheInnerCriticOnTheCode) {
  for (CriticKind inner : {CriticKind::Linear, CriticKind::Cascade}) {
    CodedCriticParams code;
    code.inner = inner;
    code.centres = 4;
    code.step_gain = 3.0;
    CascadeCriticParams p = inner_params();
    Rng rng_a(7);
    CodedCritic coded(code, p, 2, rng_a);
    p.output_step *= 3.0;
    p.hidden_step *= 3.0;
    Rng rng_b(7);
    auto plain = make_critic(inner, p, coded.code_units(), rng_b);
    Rng data(3);
    std::vector<double> f(static_cast<std::size_t>(coded.code_units()));
    for (int episode = 0; episode < 6; ++episode) {
      for (int t = 0; t < 40; ++t) {
        const std::vector<double> x = {data.uniform(-2.5, 2.5), data.uniform(-2.5, 2.5)};
        const double r = t == 0 ? 0.0 : data.uniform(-0.1, 0.1);
        coded.encode(x, f);
        ASSERT_EQ(coded.step(x, r), plain->step(f, r)) << enum_name(inner) << " t " << t;
        ASSERT_EQ(coded.predict(x), plain->predict(f));
      }
      if (episode % 2 == 0) {
        coded.terminate(-1.0);
        plain->terminate(-1.0);
      } else {
        coded.truncate();
        plain->truncate();
      }
      EXPECT_EQ(coded.value(), plain->value());
    }
  }
}

// On a code that aliases the four states of the MRP (two centres for four states), the coded
// linear critic converges to linear TD(lambda)'s fixed point on that code, a different point for
// each lambda.
TEST(CodedCritic, ConvergesToTdLambdasFixedPointOnItsCode) {
  const test::Mrp mrp;
  const double gamma = 0.8;
  const std::array<double, test::Mrp::kStates> where = {-1.0, 1.0, 0.5, 1.0};
  CodedCriticParams code;
  code.layout = CriticCodeLayout::Full;
  code.centres = 2;
  code.range = 1.0;
  Rng rng0(1);
  CascadeCriticParams probe;
  probe.gamma = gamma;
  CodedCritic layout(code, probe, 1, rng0);
  auto features = [&](int s) { return std::array<double, 1>{where[static_cast<std::size_t>(s)]}; };
  Eigen::MatrixXd phi(test::Mrp::kStates, 2);
  for (int s = 0; s < test::Mrp::kStates; ++s) {
    std::vector<double> f(2);
    layout.encode(features(s), f);
    for (int k = 0; k < 2; ++k) phi(s, k) = f[static_cast<std::size_t>(k)];
  }
  const std::vector<double> lambdas = {0.0, 0.5, 1.0};
  std::vector<Eigen::Vector4d> fixed;
  for (double lambda : lambdas) fixed.push_back(mrp.td_lambda_fixed_point(phi, gamma, lambda));
  ASSERT_GT((fixed[0] - fixed[2]).cwiseAbs().maxCoeff(), 0.025);
  for (std::size_t i = 0; i < lambdas.size(); ++i) {
    CascadeCriticParams p;
    p.gamma = gamma;
    p.bias_input = 0.0;
    p.bootstrap_lambda = lambdas[i];
    const double eps = 0.05;
    p.output_step = eps;
    Rng rng(12);
    CodedCritic c(code, p, 1, rng);
    const auto v = test::train_on_mrp_features(
        c, mrp, 100000, 5000.0, [&](double f) { c.set_step_sizes(0.0, eps * f); }, rng, features);
    EXPECT_LT((v - fixed[i]).cwiseAbs().maxCoeff(), 0.005)
        << "lambda " << lambdas[i] << ": got " << v.transpose() << " TD(lambda) "
        << fixed[i].transpose();
  }
}

TEST(CodedCritic, SaveRoundTripContinuesBitIdentically) {
  CodedCriticParams code;
  code.inner = CriticKind::Cascade;
  Rng rng(5);
  CodedCritic a(code, inner_params(), 2, rng);
  Rng data(9);
  auto x = [&] { return std::vector<double>{data.uniform(-2, 2), data.uniform(-2, 2)}; };
  for (int t = 0; t < 30; ++t) a.step(x(), t == 0 ? 0.0 : -0.01);
  Rng other(6);
  CodedCritic b(code, inner_params(), 2, other);
  b.from_json(a.to_json());
  EXPECT_EQ(b.value(), a.value());
  for (int t = 0; t < 30; ++t) {
    const auto xi = x();
    ASSERT_EQ(a.step(xi, 0.02), b.step(xi, 0.02));
  }
  EXPECT_EQ(a.to_json(), b.to_json());
  // Another kind's state, or an inner critic of another kind, is refused.
  EXPECT_THROW(b.from_json(LinearCritic(inner_params(), 2).to_json()), UsageError);
  nlohmann::json wrong = a.to_json();
  wrong["inner"]["kind"] = "linear";
  EXPECT_THROW(b.from_json(wrong), UsageError);
}

void expect_refused(const CodedCriticParams& code, int n_inputs, const std::string& what) {
  Rng rng(1);
  try {
    CodedCritic c(code, inner_params(), n_inputs, rng);
    FAIL() << what;
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(CodedCritic, RefusesBadParamsByName) {
  CodedCriticParams code;
  code.inner = CriticKind::None;
  expect_refused(code, 2, "critic_code.inner: must be linear or cascade");
  code.inner = CriticKind::Coded;
  expect_refused(code, 2, "critic_code.inner");
  code = {};
  code.centres = 1;
  expect_refused(code, 2, "critic_code.centres: must be an integer >= 2");
  code = {};
  code.range = -1.0;
  expect_refused(code, 2, "critic_code.range");
  code = {};
  code.step_gain = std::nan("");
  expect_refused(code, 2, "critic_code.step_gain");
  code = {};
  code.layout = CriticCodeLayout::Full;
  code.centres = 11;
  expect_refused(code, 5, "critic_code.centres: 11 per axis gives more than 16384 units");
}

// Through the agent (critic_kind = coded): it learns, saves and loads bit for bit.
TEST(CodedCritic, AnAgentWithACodedCriticRoundTrips) {
  AgentConfig cfg;
  cfg.critic_kind = CriticKind::Coded;
  cfg.critic.reward_units = true;
  cfg.critic_code.step_gain = 10.0;
  auto a = make_agent(cfg, 0.01, 2, 1, 3);
  Rng data(4);
  a->begin_episode();
  for (int t = 0; t < 50; ++t) {
    const double x[2] = {data.uniform(-1, 1), data.uniform(-1, 1)};
    double y[1];
    a->act(x, t == 0 ? 0.0 : -0.01, y);
  }
  auto b = agent_from_json(a->to_json());
  for (int t = 0; t < 50; ++t) {
    const double x[2] = {data.uniform(-1, 1), data.uniform(-1, 1)};
    double ya[1];
    double yb[1];
    a->act(x, 0.01, ya);
    b->act(x, 0.01, yb);
    ASSERT_EQ(ya[0], yb[0]);
    ASSERT_EQ(a->value(), b->value());
  }
  EXPECT_NE(a->value(), 0.0);
}

}  // namespace
}  // namespace cac::core
