// Tests of the algorithm pg: the EWMA baseline signal, and the baseline rate in the unit of the
// actor's time rule.
#include "cac/core/algos/pg.h"

#include <cmath>

#include <gtest/gtest.h>

#include "../toy_task.h"
#include "cac/base/error.h"
#include "cac/base/params.h"

namespace cac::core {
namespace {

// r_int = r - b with b before it sees r; b <- b + beta (r - b); r(0) skipped; carried across
// episodes.
TEST(BaselineSignal, RewardMinusEwmaBaseline) {
  BaselineSignal s(0.1);
  const double x[2] = {0.1, 0.2};
  EXPECT_EQ(s.step(x, 5.0, true), 0.0);
  EXPECT_EQ(s.baseline(), 0.0);
  double b = 0.0;
  for (double r : {0.0, 1.0, -0.5, 0.0}) {
    EXPECT_DOUBLE_EQ(s.step(x, r, false), r - b);
    b += 0.1 * (r - b);
    EXPECT_DOUBLE_EQ(s.baseline(), b);
  }
  EXPECT_DOUBLE_EQ(s.end_episode(x, -1.0, EpisodeEnd::Truncated, false), -1.0 - b);
  s.begin_episode();
  EXPECT_NE(s.baseline(), 0.0);
  EXPECT_EQ(s.value(), 0.0);
}

TEST(BaselineSignal, NoBaselineMeansRawReward) {
  BaselineSignal s(0.0);
  const double x[2] = {0.1, 0.2};
  s.step(x, 0.0, true);
  EXPECT_EQ(s.step(x, 0.7, false), 0.7);
  EXPECT_EQ(s.baseline(), 0.0);
}

// Per step as given under the per-step rule; beta = 1 - exp(-dt rate) under the continuous one,
// where only pg_baseline_rate_per_s is a key.
TEST(PgParams, TheBaselineRateFollowsTheActorsTimeRule) {
  AgentConfig cfg = test::configured({"algo=pg", "pg_baseline_rate=0.002"});
  EXPECT_EQ(cfg.algo.as<PgParams>().rate_per_step(0.01), 0.002);
  cfg = test::configured(cfg, {"actor.time_rule=continuous", "pg_baseline_rate_per_s=0.2"});
  EXPECT_NEAR(cfg.algo.as<PgParams>().rate_per_step(0.02), 1 - std::exp(-0.004), 1e-15);
  EXPECT_THROW(set_param(cfg, "pg_baseline_rate", "0.1"), UsageError);
  EXPECT_THROW(set_param(cfg, "tau_c", "1"), UsageError);  // cac's, not pg's
  AgentConfig bad = test::configured({"algo=pg", "pg_baseline_rate=2"});
  EXPECT_THROW(bad.validate(), UsageError);
}

}  // namespace
}  // namespace cac::core
