// Tests of the coded critic: its code against the normalized Gaussian grid's closed form, the
// identity with its inner critic run on the code (steps times step_gain), TD(lambda)'s fixed
// point on an aliasing code, the save round trip, the refusal of bad params, and the agent.
#include "cac/core/critics/coded_critic.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../mrp_fixture.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/agent.h"
#include "cac/core/agent_config.h"
#include "cac/core/critics/registry.h"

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

// Sets `key` of a box to the number v, exactly.
void set_number(ParamsBox& box, std::string_view key, double v) {
  const nlohmann::json j = v;
  ASSERT_TRUE(box.set({key, key, "", &j}, "")) << key;
}

// The coded critic's params with its inner critic `inner` and the inner's keys of the old test.
CodedCriticParams coded(const char* inner = "linear") {
  CodedCriticParams p;
  set_param(p, "inner", inner);
  set_param(p, "output_step", "0.01");
  if (std::string(inner) == "cascade") {
    set_param(p, "hidden_step", "0.003");
    set_param(p, "hidden_init_range", "1");
  }
  set_param(p, "reward_units", "true");
  set_param(p, "bias_input", "0");
  set_param(p, "bootstrap_lambda", "0.7");
  return p;
}

TEST(CodedCritic, PairsCodeIsTheProductOfNormalizedAxisCodesPerPair) {
  CodedCriticParams p = coded();
  p.centres = 5;
  p.range = 2.0;
  Rng rng(1);
  CodedCritic c(p, test::per_step(4, 0.95), rng);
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
  CodedCritic odd(p, test::per_step(3, 0.95), rng);
  EXPECT_EQ(odd.code_units(), 25 + 5);
  p.layout = CodeLayout::Full;
  CodedCritic full(p, test::per_step(3, 0.95), rng);
  EXPECT_EQ(full.code_units(), 125);
}

// The coded critic is its inner critic on the code, with the steps times step_gain: the same
// values bit for bit through steps, a failure and a time-out.
TEST(CodedCritic, IsTheInnerCriticOnTheCode) {
  for (const char* inner : {"linear", "cascade"}) {
    CodedCriticParams p = coded(inner);
    p.centres = 4;
    p.step_gain = 3.0;
    Rng rng_a(7);
    CodedCritic c(p, test::per_step(2, 0.95), rng_a);
    Choice plain_params = p.inner;
    set_number(plain_params.params(), "output_step", 0.01 * 3.0);
    if (std::string(inner) == "cascade")
      set_number(plain_params.params(), "hidden_step", 0.003 * 3.0);
    Rng rng_b(7);
    auto plain = make_critic(plain_params, test::per_step(c.code_units(), 0.95), rng_b);
    Rng data(3);
    std::vector<double> f(static_cast<std::size_t>(c.code_units()));
    for (int episode = 0; episode < 6; ++episode) {
      for (int t = 0; t < 40; ++t) {
        const std::vector<double> x = {data.uniform(-2.5, 2.5), data.uniform(-2.5, 2.5)};
        const double r = t == 0 ? 0.0 : data.uniform(-0.1, 0.1);
        c.encode(x, f);
        ASSERT_EQ(c.step(x, r), plain->step(f, r)) << inner << " t " << t;
        ASSERT_EQ(c.predict(x), plain->predict(f));
      }
      if (episode % 2 == 0) {
        c.terminate(-1.0);
        plain->terminate(-1.0);
      } else {
        c.truncate();
        plain->truncate();
      }
      EXPECT_EQ(c.value(), plain->value());
    }
    EXPECT_EQ(c.reward_units(), plain->reward_units());
  }
}

// On a code that aliases the four states of the MRP (two centres for four states), the coded
// linear critic converges to linear TD(lambda)'s fixed point on that code, a different point for
// each lambda.
TEST(CodedCritic, ConvergesToTdLambdasFixedPointOnItsCode) {
  const test::Mrp mrp;
  const double gamma = 0.8;
  const std::array<double, test::Mrp::kStates> where = {-1.0, 1.0, 0.5, 1.0};
  CodedCriticParams p;
  p.layout = CodeLayout::Full;
  p.centres = 2;
  p.range = 1.0;
  set_param(p, "bias_input", "0");
  Rng rng0(1);
  const CodedCritic layout(p, test::per_step(1, gamma), rng0);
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
    CodedCriticParams pi = p;
    set_number(pi.inner.params(), "bootstrap_lambda", lambdas[i]);
    const double eps = 0.05;
    Rng rng(12);
    CodedCritic c(pi, test::per_step(1, gamma), rng);
    const auto v = test::train_on_mrp_features(
        c, mrp, 100000, 5000.0, [&](double f) { c.set_step_sizes(0.0, eps * f); }, rng, features);
    EXPECT_LT((v - fixed[i]).cwiseAbs().maxCoeff(), 0.005)
        << "lambda " << lambdas[i] << ": got " << v.transpose() << " TD(lambda) "
        << fixed[i].transpose();
  }
}

TEST(CodedCritic, SaveRoundTripContinuesBitIdentically) {
  const CodedCriticParams p = coded("cascade");
  Rng rng(5);
  CodedCritic a(p, test::per_step(2, 0.95), rng);
  Rng data(9);
  auto x = [&] { return std::vector<double>{data.uniform(-2, 2), data.uniform(-2, 2)}; };
  for (int t = 0; t < 30; ++t) a.step(x(), t == 0 ? 0.0 : -0.01);
  Rng other(6);
  CodedCritic b(p, test::per_step(2, 0.95), other);
  b.from_json(a.to_json());
  EXPECT_EQ(b.value(), a.value());
  for (int t = 0; t < 30; ++t) {
    const auto xi = x();
    ASSERT_EQ(a.step(xi, 0.02), b.step(xi, 0.02));
  }
  EXPECT_EQ(a.to_json(), b.to_json());
  // An inner critic of another kind is refused.
  nlohmann::json wrong = a.to_json();
  wrong["inner"]["kind"] = "linear";
  EXPECT_THROW(b.from_json(wrong), UsageError);
  wrong = a.to_json();
  wrong["kind"] = "linear";
  EXPECT_THROW(b.from_json(wrong), UsageError);
}

void expect_refused(const CodedCriticParams& p, int n_inputs, const std::string& what) {
  Rng rng(1);
  try {
    const CodedCritic c(p, test::per_step(n_inputs, 0.95), rng);
    FAIL() << what;
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(CodedCritic, RefusesBadParamsByName) {
  CodedCriticParams p;
  set_param(p, "inner", "none");
  expect_refused(p, 2, "inner: must be linear or cascade, got none");
  set_param(p, "inner", "coded");
  expect_refused(p, 2, "inner: must be linear or cascade, got coded");
  p = {};
  p.centres = 1;
  expect_refused(p, 2, "centres: must be an integer >= 2");
  p = {};
  p.range = -1.0;
  expect_refused(p, 2, "range: must be finite and > 0");
  p = {};
  p.step_gain = std::nan("");
  expect_refused(p, 2, "step_gain: must be finite and >= 0");
  p = {};
  p.layout = CodeLayout::Full;
  p.centres = 11;
  expect_refused(p, 5, "centres: 11 per axis gives more than 16384 units");
}

// Through the agent (agent.critic.kind = coded, its 0.2.0-style names as aliases): it learns,
// saves and loads bit for bit.
TEST(CodedCritic, AnAgentWithACodedCriticRoundTrips) {
  AgentConfig cfg;
  set_param(cfg, "critic_kind", "coded");
  set_param(cfg, "critic.reward_units", "true");
  set_param(cfg, "critic_code.step_gain", "10");
  EXPECT_EQ(params_to_json(cfg)["critic"]["step_gain"], 10.0);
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
