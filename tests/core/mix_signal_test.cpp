// Tests of the mixed actor signal: r_int is the weighted sum of its parts exactly, its corners
// are the TD error and PG's r - b, it saves and loads bit for bit, bad weights are refused.
#include "core/mix_signal.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.h"
#include "core/agent.h"
#include "core/agent_config.h"

namespace cac::core {
namespace {

AgentConfig mixed(double m, double w) {
  AgentConfig cfg;
  cfg.critic.reward_units = true;
  cfg.critic.hidden_init_range = 1.0;
  cfg.critic.bias_input = 1.0;
  cfg.actor_time_rule = ActorTimeRule::Continuous;
  cfg.pg_baseline_rate_per_s = 2.0;
  cfg.signal_mix.baseline_weight = m;
  cfg.signal_mix.slow_weight = w;
  cfg.signal_mix.slow_tau_c = 1.5;
  cfg.signal_mix.slow_lambda = 0.8;
  return cfg;
}

// Drives a signal and its parts, built separately, with the same observations and rewards;
// `check(r_int, fast, slow, baseline)` sees every step's values.
template <class Check>
void drive(const AgentConfig& cfg, std::uint64_t seed, Check check) {
  const double dt = 0.02;
  MixSignal mix(cfg, dt, 2, seed);
  CriticSignal fast(cfg, dt, 2, seed);
  CriticSignal slow(MixSignal::slow_config(cfg), dt, 2, MixSignal::slow_seed(seed));
  BaselineSignal base(effective_pg_baseline_rate(cfg, dt));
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
  // Both weights 0: not a mix; the agent gets the plain CriticSignal.
  const AgentConfig plain = mixed(0.0, 0.0);
  EXPECT_FALSE(plain.signal_mix.enabled());
  EXPECT_NE(dynamic_cast<CriticSignal*>(make_actor_signal(plain, 0.01, 2, 1).get()), nullptr);
  EXPECT_NE(dynamic_cast<MixSignal*>(make_actor_signal(mixed(0.5, 0.0), 0.01, 2, 1).get()),
            nullptr);
  // Without a slow critic (w = 0) none is made.
  MixSignal no_slow(mixed(0.5, 0.0), 0.01, 2, 1);
  EXPECT_EQ(no_slow.slow(), nullptr);
}

TEST(MixSignal, AnAgentWithAMixSavesAndLoadsBitForBit) {
  for (const double w : {0.0, 0.5}) {
    AgentConfig cfg = mixed(0.4, w);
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
  auto refused = [](SignalMixParams p, const std::string& what) {
    try {
      p.validate("signal_mix.");
      FAIL() << what;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  SignalMixParams p;
  p.baseline_weight = 1.5;
  refused(p, "signal_mix.baseline_weight: must be in [0, 1]");
  p = {};
  p.slow_weight = -0.1;
  refused(p, "signal_mix.slow_weight");
  p = {};
  p.slow_lambda = std::nan("");
  refused(p, "signal_mix.slow_lambda");
  p = {};
  p.slow_tau_c = 0.0;
  refused(p, "signal_mix.slow_tau_c: must be finite and > 0");
  // A horizon so short that gamma underflows to 0 at this dt: refused naming the mix's keys.
  AgentConfig cfg = mixed(0.0, 0.5);
  cfg.signal_mix.slow_tau_c = 1e-300;
  try {
    MixSignal s(cfg, 0.01, 2, 1);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("signal_mix.slow_tau_c/slow_lambda: ", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace cac::core
