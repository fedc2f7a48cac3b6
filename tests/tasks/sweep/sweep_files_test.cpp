// Tests of tasks/sweep/sweep_files.cpp: trials.csv round trips, summary.csv on a known cell, and
// the strict reader's refusals.
#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_report.h"

#include <gtest/gtest.h>

#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/tasks/sweep/sweep_seeds.h"
#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

TEST(SweepFormat, TrialsCsvRoundTripsAndLeavesFailuresEmpty) {
  const SweepPlan p = small_plan();
  SweepResults r(make_tasks(p).size());
  for (const auto& t : make_tasks(p)) {
    if (t.index % 3 != 0) r[t.index] = fake_trial(t);
  }
  const std::string csv = format_trials_csv(p, r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome");
  EXPECT_NE(csv.find(",0,,"), std::string::npos);  // a failed trial: empty epochs_to_success
  EXPECT_NE(csv.find(",diverged\n"), std::string::npos);
  EXPECT_NE(csv.find(",stuck\n"), std::string::npos);
  EXPECT_NE(csv.find(",success\n"), std::string::npos);
  const SweepResults back = parse_trials_csv(p, csv, "trials.csv");
  EXPECT_EQ(format_trials_csv(p, back), csv);
}

TEST(SweepFormat, SummaryCsvOnAKnownCell) {
  SweepPlan p = small_plan();
  p.algos = {"cac"};
  p.dts = {0.01};
  p.trials = 5;
  SweepResults r(5);
  const int epochs[] = {16, 12, 30, 14};
  for (int i = 0; i < 4; ++i) {
    TrialRecord o;
    o.outcome = TrialOutcome::Success;
    o.epochs_to_success = epochs[i];
    o.epochs = epochs[i];
    r[static_cast<std::size_t>(i)] = o;
  }
  TrialRecord fail;
  fail.epochs = 7;
  fail.outcome = TrialOutcome::Diverged;
  r[4] = fail;
  const std::string csv = format_summary_csv(p, r);
  // The contract's columns first and unchanged, then ours.
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "algo,dt,trials,successes,success_rate,mean_epochs,median_epochs,p10_epochs,"
            "p90_epochs,diverged,success_rate_lo,success_rate_hi,median_all_epochs,"
            "median_all_epochs_lo,median_all_epochs_hi,p90_all_epochs,p90_all_epochs_lo,"
            "p90_all_epochs_hi,median_seconds,median_seconds_lo,median_seconds_hi,p90_seconds,"
            "p90_seconds_lo,p90_seconds_hi");
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.rfind("cac,0.01,5,4,0.8,18,15,12.6,25.8,1,", 0), 0U) << row;
  // Over all five trials (sorted 12 14 16 30 fail): median 16; p90 (h = 3.6) touches the
  // failure, so it is beyond the cap of 60; steps are 0, so seconds are 0 or inf.
  const std::string line = row.substr(0, row.size() - 1);  // split's views point into it
  const auto cells = split(line, ',');
  ASSERT_EQ(cells.size(), 24U);
  EXPECT_EQ(cells[12], "16");
  EXPECT_EQ(cells[15], ">60");
  EXPECT_EQ(cells[17], ">60");
  EXPECT_EQ(cells[18], "0");
  EXPECT_EQ(cells[21], "inf");
  const Interval w = wilson_interval(4, 5);
  EXPECT_NEAR(std::stod(std::string(cells[10])), w.lo, 1e-5);
  EXPECT_NEAR(std::stod(std::string(cells[11])), w.hi, 1e-5);
  // Deterministic: the same folder gives the same intervals.
  EXPECT_EQ(format_summary_csv(p, r), csv);
}

TEST(SweepFormat, ComparisonAgainstTheBaseline) {
  SweepPlan p = small_plan();
  p.dts = {0.01};
  p.trials = 3;
  SweepResults r(6);
  for (int i = 0; i < 6; ++i) {
    TrialRecord o;
    o.outcome = TrialOutcome::Success;
    o.epochs_to_success = i < 3 ? 40 : 10;  // cac 40 40 40, pg 10 10 10
    o.epochs = *o.epochs_to_success;
    r[static_cast<std::size_t>(i)] = o;
  }
  EXPECT_EQ(format_comparison_csv(p, r),
            "dt,algo,baseline,median_ratio,median_ratio_lo,median_ratio_hi,algo_successes,"
            "algo_trials,baseline_successes,baseline_trials,fisher_p\n"
            "0.01,pg,cac,4,4,4,3,3,3,3,1\n");
  EXPECT_EQ(format_comparison_csv(p, r, "pg"),
            "dt,algo,baseline,median_ratio,median_ratio_lo,median_ratio_hi,algo_successes,"
            "algo_trials,baseline_successes,baseline_trials,fisher_p\n"
            "0.01,cac,pg,0.25,0.25,0.25,3,3,3,3,1\n");
  const std::string md = format_summary_markdown(p, r);
  EXPECT_NE(md.find("| 0.01 | pg | 4 [4, 4] | 3/3 | 3/3 | 1 |"), std::string::npos) << md;
  const SummaryFiles files = format_summary_files(p, r);
  EXPECT_EQ(files.markdown, md);
  EXPECT_EQ(files.comparison, format_comparison_csv(p, r));
  EXPECT_EQ(files.csv, format_summary_csv(p, r));
}

TEST(SweepFormat, ParseRejectsForeignOrMalformedRows) {
  const SweepPlan p = small_plan();
  const std::string header =
      "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\n";
  const std::string seed = std::to_string(trial_seed(p.seed, "cac", 0.01, 1));
  const auto err = [&](const std::string& body) {
    try {
      parse_trials_csv(p, header + body, "d/trials.csv");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(err("cac,0.01,1," + seed + ",1,5,5,500,0.1,success\n"), "no error");
  EXPECT_NE(err("sarsa,0.01,1," + seed + ",1,5,5,500,0.1,success\n").find("line 2: algo 'sarsa'"),
            std::string::npos);
  EXPECT_NE(err("cac,0.03,1," + seed + ",1,5,5,500,0.1,success\n").find("dt 0.03"),
            std::string::npos);
  EXPECT_NE(err("cac,0.01,9," + seed + ",1,5,5,500,0.1,success\n").find("trial '9'"),
            std::string::npos);
  EXPECT_NE(err("cac,0.01,1,12345,1,5,5,500,0.1,success\n").find("seed '12345'"),
            std::string::npos);
  EXPECT_NE(err("cac,0.01,1," + seed + ",0,5,5,500,0.1,stuck\n").find("must be empty"),
            std::string::npos);
  EXPECT_NE(err("cac,0.01,1," + seed + ",1,5,5,500,0.1\n").find("columns"), std::string::npos);
  EXPECT_EQ(err("cac,0.01,1," + seed + ",0,,5,500,0.1,diverged\n"), "no error");
  EXPECT_NE(err("cac,0.01,1," + seed + ",0,,5,500,0.1,success\n").find("outcome 'success'"),
            std::string::npos);
  EXPECT_NE(err("cac,0.01,1," + seed + ",1,5,5,500,0.1,diverged\n").find("outcome"),
            std::string::npos);
  const std::string row = "cac,0.01,1," + seed + ",1,5,5,500,0.1,success\n";
  EXPECT_NE(err(row + row).find("line 3: trial listed twice"), std::string::npos);
  EXPECT_THROW(parse_trials_csv(p, "a,b\n", "t.csv"), UsageError);
  // The first version's file, without outcome, is still read (failures then were all stuck).
  const std::string legacy =
      "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s\n"
      "cac,0.01,1," +
      seed + ",0,,60,500,0.1\n";
  const SweepResults old = parse_trials_csv(p, legacy, "old.csv");
  std::size_t idx = 0;
  for (const auto& t : make_tasks(p)) {
    if (t.algo == "cac" && t.dt == 0.01 && t.trial == 1) idx = t.index;
  }
  const auto& r = old[idx];
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->success());
  EXPECT_FALSE(r->diverged());
}

TEST(SweepFormat, DtIsShortestRoundTrip) {
  SweepPlan p = small_plan();
  p.dts = {0.0025, 1.0 / 3.0};
  p.trials = 1;
  SweepResults r(p.tasks());
  for (const auto& t : make_tasks(p)) r[t.index] = fake_trial(t);
  const std::string csv = format_trials_csv(p, r);
  EXPECT_NE(csv.find("\ncac,0.0025,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\npg,0.3333333333333333,0,"), std::string::npos) << csv;
}

TEST(SweepFormat, StoredTrialsReadEveryRowWithoutAPlan) {
  const SweepPlan p = small_plan();
  SweepResults r(p.tasks());
  for (const auto& t : make_tasks(p)) r[t.index] = fake_trial(t);
  const auto rows = parse_stored_trials(format_trials_csv(p, r), "t.csv");
  const auto tasks = make_tasks(p);
  ASSERT_EQ(rows.size(), tasks.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {  // canonical order, each row as written
    EXPECT_EQ(rows[i].algo, tasks[i].algo);
    EXPECT_EQ(rows[i].dt, tasks[i].dt);
    EXPECT_EQ(rows[i].trial, tasks[i].trial);
    EXPECT_EQ(rows[i].seed, tasks[i].seed);
    EXPECT_EQ(rows[i].record.outcome, r[tasks[i].index]->outcome);
    EXPECT_EQ(rows[i].record.epochs_to_success, r[tasks[i].index]->epochs_to_success);
    EXPECT_EQ(rows[i].record.steps, r[tasks[i].index]->steps);
  }
  const std::string header =
      "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\n";
  const auto err = [&](const std::string& body) {
    try {
      parse_stored_trials(header + body, "d/t.csv");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Any algorithm, dt and seed: there is no plan to hold them against.
  EXPECT_EQ(err("sarsa,0.03,99,12345,1,5,5,500,0.1,success\n"), "no error");
  EXPECT_NE(err("cac,0,1,5,1,5,5,500,0.1,success\n").find("line 2: bad dt '0'"), std::string::npos);
  EXPECT_NE(err("cac,nan,1,5,1,5,5,500,0.1,success\n").find("bad dt"), std::string::npos);
  EXPECT_NE(err("cac,0.01,-1,5,1,5,5,500,0.1,success\n").find("bad trial"), std::string::npos);
  EXPECT_NE(err("cac,0.01,1,-5,1,5,5,500,0.1,success\n").find("bad seed"), std::string::npos);
  EXPECT_NE(err(",0.01,1,5,1,5,5,500,0.1,success\n").find("empty algo"), std::string::npos);
  EXPECT_NE(err("cac,0.01,1,5,0,5,5,500,0.1,stuck\n").find("must be empty"), std::string::npos);
  EXPECT_NE(err("cac,0.01,1,5,1,5,5,500\n").find("columns"), std::string::npos);
  EXPECT_THROW(parse_stored_trials("a,b\n", "t.csv"), UsageError);
  EXPECT_THROW(parse_stored_trials("", "t.csv"), UsageError);
  const auto legacy = parse_stored_trials(
      "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s\n"
      "cac,0.01,1,5,0,,60,500,0.1\n",
      "old.csv");
  ASSERT_EQ(legacy.size(), 1U);
  EXPECT_EQ(legacy[0].record.outcome, TrialOutcome::Stuck);
}

// Rows that no trial can have produced fed the statistics of --resume, compare and summarize
// without a word: each reader refuses them naming the file and line (and, with a plan, a row
// beyond its epoch cap).
TEST(SweepFormat, InconsistentRowsAreRefusedByEveryReader) {
  const SweepPlan p = small_plan();  // max_epochs 60
  const std::string header =
      "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome\n";
  const std::string seed = std::to_string(trial_seed(p.seed, "cac", 0.01, 1));
  const auto planned = [&](const std::string& record) {
    try {
      parse_trials_csv(p, header + "cac,0.01,1," + seed + "," + record + "\n", "d/trials.csv");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto stored = [&](const std::string& record) {
    try {
      parse_stored_trials(header + "cac,0.01,1," + seed + "," + record + "\n", "d/t.csv");
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(planned("1,999999,1,500,0.1,success"),
            "d/trials.csv line 2: epochs_to_success 999999 is not in 1..epochs (1)");
  EXPECT_EQ(stored("1,999999,1,500,0.1,success"),
            "d/t.csv line 2: epochs_to_success 999999 is not in 1..epochs (1)");
  EXPECT_EQ(stored("1,0,1,500,0.1,success"),
            "d/t.csv line 2: epochs_to_success 0 is not in 1..epochs (1)");
  EXPECT_EQ(stored("0,,0,0,0.1,stuck"),
            "d/t.csv line 2: epochs 0: a trial runs at least one epoch");
  EXPECT_EQ(stored("0,,5,0,0.1,stuck"),
            "d/t.csv line 2: steps 0 for 5 finished epochs (each takes a step)");
  EXPECT_EQ(planned("0,,5,4,0.1,stuck"),
            "d/trials.csv line 2: steps 4 for 5 finished epochs (each takes a step)");
  // A trial that diverged in its first epoch has no step counted: consistent.
  EXPECT_EQ(stored("0,,1,0,0.1,diverged"), "no error");
  EXPECT_EQ(stored("0,,2,0,0.1,diverged"),
            "d/t.csv line 2: steps 0 for 1 finished epochs (each takes a step)");
  // Beyond the plan's cap: only a reader with a plan knows the cap.
  EXPECT_EQ(planned("0,,2147483647,2147483647,0.1,stuck"),
            "d/trials.csv line 2: epochs 2147483647 exceeds the sweep's max_epochs 60");
  EXPECT_EQ(stored("0,,2147483647,2147483647,0.1,stuck"), "no error");
  EXPECT_EQ(planned("0,,60,60,0.1,stuck"), "no error");
  EXPECT_EQ(planned("0,,60,60,inf,stuck").find("d/trials.csv line 2: bad wall_s"), 0U);
}

TEST(SweepFormat, RecordInconsistencyNamesWhatNoTrialGives) {
  TrialRecord r;
  r.outcome = TrialOutcome::Success;
  r.epochs = 3;
  r.steps = 3;
  EXPECT_EQ(record_inconsistency(r, 0), "a success without epochs_to_success");
  r.epochs_to_success = 3;
  EXPECT_EQ(record_inconsistency(r, 0), std::nullopt);
  EXPECT_EQ(record_inconsistency(r, 3), std::nullopt);
  EXPECT_EQ(record_inconsistency(r, 2), "epochs 3 exceeds the sweep's max_epochs 2");
  r.wall_s = -1.0;
  EXPECT_EQ(record_inconsistency(r, 0), "wall_s -1 is not a finite time >= 0");
}

}  // namespace
}  // namespace cac::tasks
