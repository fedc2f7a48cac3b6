// Tests of the direct policy-gradient agent: r_int = r - EWMA baseline, shared actor seeding.
#include "core/pg_agent.h"

#include <gtest/gtest.h>

#include "core/cac_agent.h"

namespace cac::core {
namespace {

TEST(PgAgent, IntrinsicRewardIsRewardMinusBaseline) {
  AgentConfig cfg;
  cfg.algo = "pg";
  cfg.pg_baseline_rate = 0.1;
  PgAgent agent(cfg, 0.01, 2, 1, 3);
  agent.begin_episode();
  const double x[2] = {0.1, 0.2};
  double action = 0.0;
  double b = 0.0;
  agent.act(x, 0.0, std::span<double>(&action, 1));
  EXPECT_EQ(agent.intrinsic_reward(), 0.0);
  EXPECT_EQ(agent.baseline(), 0.0);  // r(0) is skipped
  for (double r : {0.0, 1.0, -0.5, 0.0}) {
    agent.act(x, r, std::span<double>(&action, 1));
    EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), r - b);
    b += 0.1 * (r - b);
    EXPECT_DOUBLE_EQ(agent.baseline(), b);
  }
  agent.end_episode(x, -1.0, EpisodeEnd::Terminated);
  EXPECT_DOUBLE_EQ(agent.intrinsic_reward(), -1.0 - b);
  EXPECT_EQ(agent.value(), 0.0);
  EXPECT_EQ(agent.actor().output_trace().norm(), 0.0);
}

TEST(PgAgent, NoBaselineMeansRawReward) {
  AgentConfig cfg;
  cfg.algo = "pg";
  cfg.pg_baseline_rate = 0.0;
  PgAgent agent(cfg, 0.01, 2, 1, 3);
  const double x[2] = {0.1, 0.2};
  double action = 0.0;
  agent.begin_episode();
  agent.act(x, 0.0, std::span<double>(&action, 1));
  agent.act(x, 0.7, std::span<double>(&action, 1));
  EXPECT_EQ(agent.intrinsic_reward(), 0.7);
}

// Same seed => the same actor initialisation and noise as the CAC agent: the first action of
// an episode (before any learning) is identical.
TEST(PgAgent, SharesActorSeedingWithCac) {
  AgentConfig cfg;
  cfg.actor.init_weight_range = 0.5;
  cfg.algo = "pg";
  PgAgent pg(cfg, 0.01, 2, 1, 42);
  cfg.algo = "cac";
  CacAgent cac(cfg, 0.01, 2, 1, 42);
  EXPECT_EQ((pg.actor().output_weights() - cac.actor().output_weights()).norm(), 0.0);
  const double x[2] = {0.3, -0.4};
  double a = 0, b = 0;
  pg.begin_episode();
  cac.begin_episode();
  pg.act(x, 0.0, std::span<double>(&a, 1));
  cac.act(x, 0.0, std::span<double>(&b, 1));
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace cac::core
