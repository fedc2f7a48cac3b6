// Tests of the ASE/ACE agent: the update rules against steps computed by hand, the internal
// reinforcement at a failure (p = 0) and at a time-out, exploration off, save/load round trip,
// bad configurations, and convergence of the ACE to the exact discounted value of a chain.
#include "cac/core/algos/asace.h"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/agent.h"

namespace cac::core {
namespace {

constexpr double kDt = 0.02;  // [s] unused by the rules, kept in the save format

AgentConfig asace_config(double noise_std) {
  AgentConfig cfg;
  set_param(cfg, "algo", "asace");
  cfg.algo.as<AsaceParams>().asace.noise_std = noise_std;
  return cfg;
}

AseAceParams& asace_of(AgentConfig& cfg) { return cfg.algo.as<AsaceParams>().asace; }

AseAceAgent make(double noise_std, int obs_dim, std::uint64_t seed = 7) {
  return AseAceAgent(asace_config(noise_std), AgentShape{kDt, obs_dim, 1, seed});
}

constexpr std::array<double, 2> kA{1.0, 0.0};
constexpr std::array<double, 2> kB{0.0, 1.0};

// The paper's parameters (alpha 1000, beta 0.5, gamma 0.95, delta 0.9, lambda 0.8), no noise.
// Each expected number below is worked out by hand from the rules in ase_ace_agent.h.
TEST(AseAceAgent, UpdateRulesMatchHandComputedSteps) {
  AseAceAgent agent = make(0.0, 2);
  std::array<double, 1> y{};
  agent.begin_episode();
  agent.act(kA, 0.0, y);  // t=0: no update; y = sign(0) = +1; e = (.1, 0), xbar = (.2, 0)
  EXPECT_EQ(y[0], 1.0);
  EXPECT_EQ(agent.intrinsic_reward(), 0.0);
  EXPECT_NEAR(agent.ase_trace()[0], 0.1, 1e-15);
  EXPECT_NEAR(agent.ace_trace()[0], 0.2, 1e-15);

  // t=1, r = 0.5: p = 0, r_hat = 0.5; w = 1000*.5*(.1,0) = (50, 0); v = .5*.5*(.2,0) = (.05, 0).
  agent.act(kB, 0.5, y);
  EXPECT_NEAR(agent.intrinsic_reward(), 0.5, 1e-15);
  EXPECT_NEAR(agent.ase_weights()[0], 50.0, 1e-12);
  EXPECT_NEAR(agent.ace_weights()[0], 0.05, 1e-15);
  EXPECT_EQ(y[0], 1.0);  // w . B = 0
  // e = .9*(.1,0) + .1*(0,1) = (.09, .1); xbar = .8*(.2,0) + .2*(0,1) = (.16, .2)
  EXPECT_NEAR(agent.ase_trace()[1], 0.1, 1e-15);
  EXPECT_NEAR(agent.ace_trace()[0], 0.16, 1e-15);

  // t=2, r = 0: p = v.A = .05; p(t-1) = v.B = 0; r_hat = .95*.05 = .0475;
  // w = (50 + 1000*.0475*.09, 1000*.0475*.1) = (54.275, 4.75); v = (.05 + .5*.0475*.16,
  // .5*.0475*.2) = (.0538, .00475).
  agent.act(kA, 0.0, y);
  EXPECT_NEAR(agent.value(), 0.05, 1e-15);
  EXPECT_NEAR(agent.intrinsic_reward(), 0.0475, 1e-15);
  EXPECT_NEAR(agent.ase_weights()[0], 54.275, 1e-11);
  EXPECT_NEAR(agent.ase_weights()[1], 4.75, 1e-12);
  EXPECT_NEAR(agent.ace_weights()[0], 0.0538, 1e-15);
  EXPECT_NEAR(agent.ace_weights()[1], 0.00475, 1e-15);
  EXPECT_EQ(y[0], 1.0);
}

// At a failure p(T) = 0: r_hat = r - p(T-1), then every trace is cleared.
TEST(AseAceAgent, FailureUsesZeroPredictionAndClearsTraces) {
  AseAceAgent agent = make(0.0, 2);
  std::array<double, 1> y{};
  agent.begin_episode();
  agent.act(kA, 0.0, y);
  agent.act(kB, 0.5, y);  // v = (.05, 0) as above
  agent.act(kA, 0.0, y);  // v = (.0538, .00475); p(t-1) for the next step = v.A = .0538
  // e = .9*(.09,.1) + .1*(1,0) = (.181, .09); xbar = .8*(.16,.2) + .2*(1,0) = (.328, .16)
  const Eigen::VectorXd w = agent.ase_weights();
  const Eigen::VectorXd v = agent.ace_weights();
  agent.end_episode(kB, -1.0, EpisodeEnd::Terminated);
  const double r_hat = -1.0 - 0.0538;  // p(T) = 0 although v.B = .00475
  EXPECT_EQ(agent.value(), 0.0);
  EXPECT_NEAR(agent.intrinsic_reward(), r_hat, 1e-15);
  EXPECT_NEAR(agent.ase_weights()[0], w[0] + 1000.0 * r_hat * 0.181, 1e-10);
  EXPECT_NEAR(agent.ase_weights()[1], w[1] + 1000.0 * r_hat * 0.09, 1e-10);
  EXPECT_NEAR(agent.ace_weights()[0], v[0] + 0.5 * r_hat * 0.328, 1e-14);
  EXPECT_NEAR(agent.ace_weights()[1], v[1] + 0.5 * r_hat * 0.16, 1e-14);
  EXPECT_EQ(agent.ase_trace().norm(), 0.0);
  EXPECT_EQ(agent.ace_trace().norm(), 0.0);
}

// A time-out bootstraps on p(T) = v . x(T).
TEST(AseAceAgent, TimeOutBootstrapsOnThePrediction) {
  AseAceAgent agent = make(0.0, 2);
  std::array<double, 1> y{};
  agent.begin_episode();
  agent.act(kA, 0.0, y);
  agent.act(kB, 0.5, y);
  agent.act(kA, 0.0, y);
  agent.end_episode(kB, 0.0, EpisodeEnd::Truncated);
  EXPECT_NEAR(agent.value(), 0.00475, 1e-15);
  EXPECT_NEAR(agent.intrinsic_reward(), 0.95 * 0.00475 - 0.0538, 1e-15);
  EXPECT_EQ(agent.ase_trace().norm(), 0.0);
}

TEST(AseAceAgent, ExplorationOffIsGreedyAndFreezesTheAse) {
  AseAceAgent agent = make(10.0, 2);  // noise that would flip signs often
  agent.set_exploration(false);
  std::array<double, 1> y{};
  agent.begin_episode();
  for (int t = 0; t < 50; ++t) {
    agent.act(t % 2 ? kA : kB, t % 3 ? 0.0 : -0.3, y);
    EXPECT_EQ(y[0], 1.0);  // w stays 0: sign(0) = +1 every step
  }
  EXPECT_EQ(agent.ase_weights().norm(), 0.0);
  EXPECT_GT(agent.ace_weights().norm(), 0.0);  // the ACE keeps learning
}

TEST(AseAceAgent, SaveLoadRoundTripContinuesIdentically) {
  AseAceAgent agent = make(0.5, 2, 11);
  std::array<double, 1> y{};
  agent.begin_episode();
  for (int t = 0; t < 20; ++t) agent.act(t % 2 ? kA : kB, t % 5 ? 0.0 : -1.0, y);
  auto copy = agent_from_json(agent.to_json());
  ASSERT_EQ(copy->algo(), "asace");
  EXPECT_EQ(copy->to_json(), agent.to_json());
  std::array<double, 1> y2{};
  for (int t = 0; t < 200; ++t) {
    const auto& x = (t * 7) % 3 ? kA : kB;
    agent.act(x, t % 4 ? 0.0 : -0.2, y);
    copy->act(x, t % 4 ? 0.0 : -0.2, y2);
    ASSERT_EQ(y[0], y2[0]) << t;
  }
  EXPECT_EQ(copy->to_json(), agent.to_json());
}

TEST(AseAceAgent, RejectsBadConfigurationAndShapes) {
  AgentConfig cfg = asace_config(0.01);
  asace_of(cfg).delta = 1.5;
  EXPECT_THROW(make_agent(cfg, kDt, 2, 1, 1), UsageError);
  cfg = asace_config(0.01);
  asace_of(cfg).gamma = std::nan("");
  EXPECT_THROW(make_agent(cfg, kDt, 2, 1, 1), UsageError);
  EXPECT_THROW(make_agent(asace_config(0.01), kDt, 2, 2, 1), UsageError);
  auto ok = make_agent(asace_config(0.01), kDt, 2, 1, 1);
  nlohmann::json j = ok->to_json();
  j["state"]["ace"]["v"] = {1.0, 2.0, 3.0};
  EXPECT_THROW(agent_from_json(j), UsageError);
  std::array<double, 1> y{};
  EXPECT_THROW(ok->act(std::array{1.0}, 0.0, y), RuntimeFailure);
}

// A deterministic chain s_0 -> ... -> s_{N-1} -> failure (r = -1), one-hot inputs: every
// r_hat vanishes only at p(s_k) = -gamma^(N-1-k), the exact discounted value, whatever the
// trace decay lambda. The ACE must converge there.
TEST(AseAceAgent, AceConvergesToTheExactDiscountedValueOfAChain) {
  constexpr int kN = 6;
  AseAceAgent agent = make(0.01, kN);
  std::array<double, 1> y{};
  std::vector<double> x(kN);
  auto state = [&](int k) {
    std::fill(x.begin(), x.end(), 0.0);
    x[static_cast<std::size_t>(k)] = 1.0;
    return std::span<const double>(x);
  };
  constexpr int kEpisodes = 3000;
  for (int ep = 0; ep < kEpisodes; ++ep) {
    agent.begin_episode();
    for (int k = 0; k < kN; ++k) agent.act(state(k), 0.0, y);
    agent.end_episode(state(0), -1.0, EpisodeEnd::Terminated);
  }
  constexpr double kGamma = 0.95;
  for (int k = 0; k < kN; ++k) {
    EXPECT_NEAR(agent.ace_weights()[k], -std::pow(kGamma, kN - 1 - k), 1e-9) << "s_" << k;
  }
}

}  // namespace
}  // namespace cac::core
