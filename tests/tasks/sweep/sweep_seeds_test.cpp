// Tests of tasks/sweep/sweep_seeds.cpp: a trial's seed depends on (seed, algo, dt, trial) only.
#include "cac/tasks/sweep/sweep_seeds.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

TEST(SweepSeeds, DependOnlyOnSeedAlgoDtTrial) {
  const std::uint64_t s = trial_seed(1, "cac", 0.01, 3);
  EXPECT_EQ(s, trial_seed(1, "cac", 0.01, 3));
  EXPECT_EQ(s, trial_seed(1, "cac", 0.010, 3));  // same double, same trial
  EXPECT_NE(s, trial_seed(2, "cac", 0.01, 3));
  EXPECT_NE(s, trial_seed(1, "pg", 0.01, 3));
  EXPECT_NE(s, trial_seed(1, "cac", 0.02, 3));
  EXPECT_NE(s, trial_seed(1, "cac", 0.01, 4));

  // A trial's seed is the same in any plan that contains it: other cells, their order and
  // the trial count do not enter.
  SweepPlan a = small_plan();
  SweepPlan b = a;
  b.algos = {"pg", "cac", "cac-bias"};
  b.dts = {0.005, 0.04};
  b.trials = 9;
  std::map<std::tuple<std::string, double, int>, std::uint64_t> seeds_a;
  for (const auto& t : make_tasks(a)) seeds_a[{t.algo, t.dt, t.trial}] = t.seed;
  int shared = 0;
  for (const auto& t : make_tasks(b)) {
    const auto it = seeds_a.find({t.algo, t.dt, t.trial});
    if (it == seeds_a.end()) continue;
    EXPECT_EQ(it->second, t.seed);
    ++shared;
  }
  EXPECT_EQ(shared, 2 * 1 * 4);  // cac, pg × 0.005 × trials 0..3

  // No two trials of a full paper-sized grid share a seed.
  SweepPlan big = a;
  big.algos = {"cac", "pg", "cac-nocritic", "cac-linear", "cac-bias", "pg-bias"};
  big.dts = {0.04, 0.02, 0.01, 0.005, 0.0025};
  big.trials = 100;
  std::set<std::uint64_t> all;
  for (const auto& t : make_tasks(big)) {
    EXPECT_LE(t.seed, static_cast<std::uint64_t>(INT64_MAX));  // `cac train --seed` takes it
    all.insert(t.seed);
  }
  EXPECT_EQ(all.size(), big.algos.size() * big.dts.size() * 100);
}

}  // namespace
}  // namespace cac::tasks
