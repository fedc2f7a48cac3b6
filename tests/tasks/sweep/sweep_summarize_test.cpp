// Tests of tasks/sweep/sweep_summarize.cpp: a folder's own trials.csv summarizes to its sweep's
// cells exactly, files pool per label and dt, a lower cap re-censors, and the refusals.
#include "cac/tasks/sweep/sweep_summarize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cac/base/error.h"
#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

// The small plan's fake trials, made what a sweep writes: a stuck trial ran to the cap.
SweepResults sweep_like(const SweepPlan& p) {
  SweepResults r(p.tasks());
  for (const auto& t : make_tasks(p)) {
    TrialRecord o = fake_trial(t);
    if (o.outcome == TrialOutcome::Stuck) o.epochs = p.max_epochs;
    r[t.index] = o;
  }
  return r;
}

TrialsInput input(const std::string& label, const std::string& csv) {
  return {"t.csv", label, parse_stored_trials(csv, "t.csv"), ""};
}

TEST(SweepSummarize, AFoldersTrialsCsvGivesItsSweepsCells) {
  SweepPlan p = small_plan();
  p.trials = 9;
  const SweepResults r = sweep_like(p);
  const auto cells = summarize_trials({input("", format_trials_csv(p, r))}, p.max_epochs, p.seed);
  const auto want = labelled_cells(p, r);
  EXPECT_EQ(format_intervals_markdown(cells, p.max_epochs),
            format_intervals_markdown(want, p.max_epochs));
  EXPECT_EQ(format_comparison_csv(cells, "cac", p.max_epochs),
            format_comparison_csv(want, "cac", p.max_epochs));
}

TEST(SweepSummarize, FilesOfOneLabelPoolAndLabelsKeepTheirOrder) {
  SweepPlan p = small_plan();
  p.trials = 6;
  const SweepResults r = sweep_like(p);
  // The first 2 trials of each cell in one file, the other 4 in another (trial seeds do not
  // depend on --trials, so a 2-trial sweep holds the first 2 of each cell).
  const auto index_in_p = [&](const TrialTask& t) {
    const auto a = static_cast<std::size_t>(std::find(p.algos.begin(), p.algos.end(), t.algo) -
                                            p.algos.begin());
    const auto d =
        static_cast<std::size_t>(std::find(p.dts.begin(), p.dts.end(), t.dt) - p.dts.begin());
    return p.task_index(a, d, t.trial);
  };
  SweepPlan first = p;
  first.trials = 2;
  SweepResults r_first(first.tasks());
  for (const auto& t : make_tasks(first)) r_first[t.index] = r[index_in_p(t)];
  const SweepPlan& rest = p;
  SweepResults r_rest = r;
  for (const auto& t : make_tasks(p)) {
    if (t.trial < first.trials) r_rest[t.index].reset();
  }
  const auto pooled = summarize_trials(
      {input("", format_trials_csv(first, r_first)), input("", format_trials_csv(rest, r_rest))},
      p.max_epochs, p.seed);
  const auto whole = labelled_cells(p, r);
  ASSERT_EQ(pooled.size(), whole.size());  // cac's three dts, then pg's: the canonical order
  for (std::size_t i = 0; i < whole.size(); ++i) {
    EXPECT_EQ(pooled[i].label, whole[i].label);
    EXPECT_EQ(pooled[i].dt, whole[i].dt);
    EXPECT_EQ(pooled[i].stats->trials, whole[i].stats->trials);
    EXPECT_EQ(pooled[i].stats->successes, whole[i].stats->successes);
    // A quantile does not depend on the order of the sample.
    EXPECT_EQ(pooled[i].stats->median_epochs.value, whole[i].stats->median_epochs.value);
    EXPECT_EQ(pooled[i].stats->p90_epochs.value, whole[i].stats->p90_epochs.value);
  }
  // LABEL= names a one-algorithm file's rows, and prefixes a several-algorithm file's.
  SweepPlan cac_only = p;
  cac_only.algos = {"cac"};
  SweepResults r_cac(cac_only.tasks());
  for (const auto& t : make_tasks(cac_only)) r_cac[t.index] = r[t.index];
  const auto named = summarize_trials(
      {input("new", format_trials_csv(cac_only, r_cac)), input("old", format_trials_csv(p, r))},
      p.max_epochs, p.seed);
  ASSERT_EQ(named.size(), 9U);
  EXPECT_EQ(named[0].label, "new");
  EXPECT_EQ(named[3].label, "old:cac");
  EXPECT_EQ(named[6].label, "old:pg");
  // Same rows, same algo and dt: the same bootstrap seed, so the same intervals.
  EXPECT_EQ(named[0].stats->median_epochs.interval.lo, named[3].stats->median_epochs.interval.lo);
  EXPECT_EQ(named[0].stats->median_epochs.interval.hi, named[3].stats->median_epochs.interval.hi);
}

TEST(SweepSummarize, ALowerCapCountsLaterSuccessesAsFailures) {
  const std::string csv =
      "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\n"
      "cac,0.01,0,1,1,10,10,100,0,success\n"
      "cac,0.01,1,2,1,30,30,300,0,success\n"
      "cac,0.01,2,3,1,50,50,500,0,success\n"
      "cac,0.01,3,4,0,,60,600,0,stuck\n";
  const auto at60 = summarize_trials({input("", csv)}, 60, 1);
  EXPECT_EQ(at60[0].stats->successes, 3);
  EXPECT_DOUBLE_EQ(at60[0].stats->median_epochs.value, 40.0);  // (30 + 50) / 2
  const auto at40 = summarize_trials({input("", csv)}, 40, 1);
  EXPECT_EQ(at40[0].stats->successes, 2);
  EXPECT_TRUE(std::isinf(at40[0].stats->median_epochs.value));  // between 30 and a failure
  EXPECT_TRUE(std::isinf(at40[0].stats->median_seconds.value));
  const auto at30 = summarize_trials({input("", csv)}, 30, 1);
  EXPECT_EQ(at30[0].stats->successes, 2);  // a success at exactly the cap is within it
}

TEST(SweepSummarize, RefusesACapAboveTheRunsAndATrialTwice) {
  const std::string csv =
      "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\n"
      "cac,0.01,0,1,1,10,10,100,0,success\n"
      "cac,0.01,1,2,0,,60,600,0,stuck\n"
      "cac,0.01,2,3,0,,7,70,0,diverged\n";  // a divergence ends early at any cap
  const auto err = [](const std::vector<TrialsInput>& in, int cap) {
    try {
      summarize_trials(in, cap, 1);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(err({input("", csv)}, 60), "no error");
  EXPECT_NE(err({input("", csv)}, 100).find("t.csv line 3: a trial stuck after 60 epochs"),
            std::string::npos);
  EXPECT_NE(err({input("", csv), input("", csv)}, 60).find("line 2: trial seed 1 is already in"),
            std::string::npos);
  EXPECT_EQ(err({input("a", csv), input("b", csv)}, 60), "no error");  // two labels, two cells
  EXPECT_NE(err({input("", csv)}, 0).find("--max-epochs"), std::string::npos);
}

}  // namespace
}  // namespace cac::tasks
