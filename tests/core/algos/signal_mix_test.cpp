// Tests of the mixed actor signal: r_int is the weighted sum of its parts exactly, its corners
// are the TD error and PG's r - b, it saves and loads bit for bit, bad weights are refused.
#include "cac/core/algos/signal_mix.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/agent.h"
#include "cac/core/agent_config.h"

namespace cac::core {
namespace {

AgentConfig mixed(double m, double w) {
  AgentConfig cfg;
  set_param(cfg, "critic.reward_units", "true");
  set_param(cfg, "critic.hidden_init_range", "1");
  set_param(cfg, "critic.bias_input", "1");
  set_param(cfg, "actor_time_rule", "continuous");
  set_param(cfg, "signal_mix.baseline_rate_per_s", "2");
  set_param(cfg, "signal_mix.baseline_weight", std::to_string(m));
  set_param(cfg, "signal_mix.slow_weight", std::to_string(w));
  set_param(cfg, "signal_mix.slow_tau_c", "1.5");
  set_param(cfg, "signal_mix.slow_lambda", "0.8");
  return cfg;
}

const CacParams& cac(const AgentConfig& cfg) { return cfg.algo.as<CacParams>(); }

// Drives a signal and its parts, built separately, with the same observations and rewards;
// `check(r_int, fast, slow, baseline)` sees every step's values.
template <class Check>
void drive(const AgentConfig& cfg, std::uint64_t seed, Check check) {
  const double dt = 0.02;
  const CacParams& p = cac(cfg);
  MixSignal mix(p, dt, 2, seed);
  CriticSignal fast(p, dt, 2, seed);
  CriticSignal slow(MixSignal::slow_params(p), dt, 2, MixSignal::slow_seed(seed));
  BaselineSignal base(-std::expm1(-dt * p.mix.baseline_rate_per_s));
  Rng data(5);
  for (int episode = 0; episode < 4; ++episode) {
    mix.begin_episode();
    fast.begin_episode();
    slow.begin_episode();
    base.begin_episode();
    for (int t = 0; t < 30; ++t) {
      const std::vector<double> x = {data.uniform(-1, 1), data.uniform(-1, 1)};
      const double r = t == 0 ? 0.0 : data.uniform(-0.05, 0.05);
      const double got = mix.step(x, r, t == 0);
      const double f = fast.step(x, r, t == 0);
      const double s = slow.step(x, r, t == 0);
      const double b = base.step(x, r, t == 0);
      if (t > 0) check(got, f, s, b);
      ASSERT_EQ(mix.value(), fast.value());
    }
    const std::vector<double> x = {data.uniform(-1, 1), data.uniform(-1, 1)};
    const EpisodeEnd end = episode % 2 == 0 ? EpisodeEnd::Terminated : EpisodeEnd::Truncated;
    const double r = end == EpisodeEnd::Terminated ? -1.0 : 0.0;
    check(mix.end_episode(x, r, end, false), fast.end_episode(x, r, end, false),
          slow.end_episode(x, r, end, false), base.end_episode(x, r, end, false));
  }
}

TEST(MixSignal, IsTheWeightedSumOfItsPartsExactly) {
  const double m = 0.3;
  const double w = 0.6;
  int n = 0;
  drive(mixed(m, w), 11, [&](double got, double f, double s, double b) {
    ASSERT_EQ(got, (1.0 - m) * ((1.0 - w) * f + w * s) + m * b);
    ++n;
  });
  EXPECT_EQ(n, 4 * 30);
}

TEST(MixSignal, ItsCornersAreTheTdErrorAndPgsSignal) {
  // m = 1: PG's r - b, bit for bit (the TD part enters with weight 0).
  drive(mixed(1.0, 0.5), 3, [](double got, double, double, double b) { ASSERT_EQ(got, b); });
  // m = 0, w = 1: the slow critic's TD error alone.
  drive(mixed(0.0, 1.0), 3, [](double got, double, double s, double) { ASSERT_EQ(got, s); });
  // Both weights 0: not a mix. Without a slow critic (w = 0) none is made.
  EXPECT_FALSE(cac(mixed(0.0, 0.0)).mix.enabled());
  const MixSignal no_slow(cac(mixed(0.5, 0.0)), 0.01, 2, 1);
  EXPECT_EQ(no_slow.slow(), nullptr);
  // The slow critic is the fast one at the mix's horizon and lambda.
  const CacParams slow = MixSignal::slow_params(cac(mixed(0.0, 0.5)));
  EXPECT_EQ(slow.tau_c, 1.5);
  nlohmann::json critic = nlohmann::json::object();
  slow.critic.params().to_json(critic);
  EXPECT_EQ(critic["bootstrap_lambda"], 0.8);
  EXPECT_EQ(params_to_json(mixed(0.0, 0.5))["critic"]["bootstrap_lambda"], 1.0);  // the fast one
}

TEST(MixSignal, AnAgentWithAMixSavesAndLoadsBitForBit) {
  for (const double w : {0.0, 0.5}) {
    const AgentConfig cfg = mixed(0.4, w);
    auto a = make_agent(cfg, 0.01, 2, 1, 9);
    Rng data(2);
    double y[1];
    for (int t = 0; t < 40; ++t) {
      const double x[2] = {data.uniform(-1, 1), data.uniform(-1, 1)};
      a->act(x, t == 0 ? 0.0 : -0.02, y);
    }
    auto b = agent_from_json(a->to_json());
    double yb[1];
    for (int t = 0; t < 40; ++t) {
      const double x[2] = {data.uniform(-1, 1), data.uniform(-1, 1)};
      a->act(x, 0.01, y);
      b->act(x, 0.01, yb);
      ASSERT_EQ(y[0], yb[0]);
      ASSERT_EQ(a->intrinsic_reward(), b->intrinsic_reward());
    }
    const double x[2] = {0.1, -0.2};
    a->end_episode(x, -1.0, EpisodeEnd::Terminated);
    b->end_episode(x, -1.0, EpisodeEnd::Terminated);
    EXPECT_EQ(a->to_json(), b->to_json());
    if (w > 0.0) {  // a file without the slow critic is refused, naming what is missing
      nlohmann::json j = a->to_json();
      j["state"].erase("critic_slow");
      try {
        agent_from_json(j);
        FAIL();
      } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("critic_slow"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(MixSignal, RefusesBadWeightsByName) {
  auto refused = [](const std::string& key, const std::string& value, const std::string& what) {
    AgentConfig cfg;
    try {
      set_param(cfg, key, value);  // (a value no number parses is refused here, naming the key)
      cfg.validate("");
      FAIL() << what;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused("signal_mix.baseline_weight", "1.5", "signal_mix.baseline_weight: must be in [0, 1]");
  refused("signal_mix.slow_weight", "-0.1", "signal_mix.slow_weight");
  refused("signal_mix.slow_lambda", "1.5", "signal_mix.slow_lambda: must be in [0, 1]");
  refused("signal_mix.slow_tau_c", "0", "signal_mix.slow_tau_c: must be finite and > 0");
  refused("signal_mix.baseline_rate", "2", "signal_mix.baseline_rate: must be in [0, 1]");
  // The mix's keys exist under the cac algorithm only.
  AgentConfig pg;
  set_param(pg, "algo", "pg");
  EXPECT_FALSE(has_key(pg, "signal_mix.baseline_weight"));
  // A horizon so short that gamma underflows to 0 at this dt: refused naming the mix's keys.
  AgentConfig cfg = mixed(0.0, 0.5);
  set_param(cfg, "signal_mix.slow_tau_c", "1e-300");
  try {
    const MixSignal s(cac(cfg), 0.01, 2, 1);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("signal_mix.slow_tau_c/slow_lambda: ", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace cac::core
