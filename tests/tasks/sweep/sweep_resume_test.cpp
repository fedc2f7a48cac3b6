// Tests of tasks/sweep/sweep_resume.cpp: the first JSON difference, and starting or resuming a
// sweep directory.
#include "cac/tasks/sweep/sweep_resume.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_journal.h"
#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

TEST(SweepJson, FirstDifferenceNamesThePath) {
  const nlohmann::json a = plan_to_json(small_plan());
  EXPECT_FALSE(first_difference(a, a).has_value());
  SweepPlan p = small_plan();
  p.max_epochs = 99;
  auto d = first_difference(a, plan_to_json(p));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "max_epochs");
  p = small_plan();
  p.configs["pg"]["x"] = 3;
  d = first_difference(a, plan_to_json(p));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "configs.pg.x");
  p = small_plan();
  p.dts[1] = 0.011;
  d = first_difference(a, plan_to_json(p));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->path, "dts[1]");
  // Through a text round trip (as resume reads it) the plan is unchanged.
  EXPECT_FALSE(first_difference(nlohmann::json::parse(a.dump(2)), a).has_value());
}

TEST_F(SweepDir, OpenRefusesAnExistingSweepWithoutResumeAndAMismatch) {
  const SweepPlan p = small_plan();
  fs::create_directories(dir("d"));
  EXPECT_EQ(open_sweep(p, dir("d"), false).size(), p.tasks());
  EXPECT_TRUE(fs::exists(dir("d") / kSweepJson));
  try {
    open_sweep(p, dir("d"), false);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
  SweepPlan other = p;
  other.max_epochs = 61;
  try {
    open_sweep(other, dir("d"), true);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'max_epochs' (stored 60, requested 61)"),
              std::string::npos)
        << e.what();
  }
  other = p;
  other.trials = 3;  // fewer trials than stored: a different sweep
  EXPECT_THROW(open_sweep(other, dir("d"), true), UsageError);
  // trials.csv without sweep.json belongs to an unknown sweep.
  fs::create_directories(dir("orphan"));
  write_file_atomic(dir("orphan") / kTrialsCsv, "x\n");
  EXPECT_THROW(open_sweep(p, dir("orphan"), true), UsageError);
}

TEST_F(SweepDir, OpenLoadsFinishedTrialsAndGrowsTheStoredPlan) {
  SweepPlan p = small_plan();
  fs::create_directories(dir("d"));
  open_sweep(p, dir("d"), false);
  SweepResults done(p.tasks());
  const auto tasks = make_tasks(p);
  done[3] = fake_trial(tasks[3]);
  write_file_atomic(dir("d") / kTrialsCsv, format_trials_csv(p, done));
  const SweepResults same = open_sweep(p, dir("d"), true);
  ASSERT_TRUE(same[3].has_value());
  EXPECT_EQ(same[3]->epochs, done[3]->epochs);
  p.trials = 5;
  const SweepResults grown = open_sweep(p, dir("d"), true);
  EXPECT_EQ(grown.size(), p.tasks());
  EXPECT_EQ(nlohmann::json::parse(read_file(dir("d") / kSweepJson)).at("trials"), 5);
}

// A sweep begun by another version of the program is resumed: the version is not part of the
// plan (what a run gives is decided by the configurations, which are compared), and its
// finished trials are kept.
TEST_F(SweepDir, AnotherProgramVersionResumesTheSweep) {
  SweepPlan p = small_plan();
  p.version = "0.2.0";
  fs::create_directories(dir("d"));
  open_sweep(p, dir("d"), false);
  SweepResults done(p.tasks());
  const auto tasks = make_tasks(p);
  done[2] = fake_trial(tasks[2]);
  write_file_atomic(dir("d") / kTrialsCsv, format_trials_csv(p, done));
  p.version = "0.3.0";
  const SweepResults resumed = open_sweep(p, dir("d"), true);
  ASSERT_TRUE(resumed[2].has_value());
  EXPECT_EQ(resumed[2]->epochs, done[2]->epochs);
  p.max_epochs = 61;  // anything else that differs is still refused
  EXPECT_THROW(open_sweep(p, dir("d"), true), UsageError);
}

// The stored trial count is read checked: 2^64 - 1 read as long long wrapped to -1, "fewer
// trials than requested", and the resume grew the plan over a sweep.json it could not read.
TEST_F(SweepDir, OpenRefusesAStoredTrialCountOutOfRange) {
  const SweepPlan p = small_plan();
  nlohmann::json stored = plan_to_json(p);
  stored["trials"] = std::numeric_limits<std::uint64_t>::max();
  fs::create_directories(dir("huge"));
  write_file_atomic(dir("huge") / kSweepJson, stored.dump(2));
  try {
    open_sweep(p, dir("huge"), true);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.json: key trials: 18446744073709551615 is out of "
                                         "range for an integer (1 .. 2147483647)"),
              std::string::npos)
        << e.what();
  }
}

// A folder written before the task preset and later parameters existed: its sweep.json lacks
// them, and resuming it with the defaults is the same sweep; a non-default value is not.
TEST_F(SweepDir, OpenReadsKeysAddedSinceTheFolderAsTheirDefaults) {
  SweepPlan p = small_plan();
  const nlohmann::json defaults = params_to_json(TrainConfig{});
  p.configs = {{"cac", defaults}, {"pg", defaults}};
  nlohmann::json old = plan_to_json(p);
  old.erase("task");
  old["configs"]["cac"]["agent"].erase("asace");
  old["configs"]["pg"]["task"].erase("actuation");
  fs::create_directories(dir("old"));
  write_file_atomic(dir("old") / kSweepJson, old.dump(2));
  EXPECT_EQ(open_sweep(p, dir("old"), true).size(), p.tasks());

  SweepPlan bsa = p;
  bsa.task = "bsa1983";
  try {
    open_sweep(bsa, dir("old"), true);
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'task' (stored \"paper2014\", requested \"bsa1983\")"),
              std::string::npos)
        << e.what();
  }
  SweepPlan force = p;
  force.configs["pg"]["task"]["actuation"] = "force";
  EXPECT_THROW(open_sweep(force, dir("old"), true), UsageError);
}

// `cac compare` of a folder whose sweep was killed: the journal's trials count, as --resume
// counts them, and the caller is told how many.
TEST_F(SweepDir, AStoredSweepMergesItsJournal) {
  const SweepPlan p = small_plan();
  fs::create_directories(dir("d"));
  open_sweep(p, dir("d"), false);
  SweepResults done(p.tasks());
  const auto tasks = make_tasks(p);
  for (std::size_t i = 0; i < 3; ++i) done[i] = fake_trial(tasks[i]);
  write_file_atomic(dir("d") / kTrialsCsv, format_trials_csv(p, done));
  std::string journal = trials_csv_header();
  for (std::size_t i = 1; i < 6; ++i) {
    journal += format_trial_row(tasks[i], done[i] ? *done[i] : fake_trial(tasks[i]));
  }
  write_file_atomic(dir("d") / kTrialsJournal, journal);
  const StoredSweep s = read_sweep_dir(dir("d"));
  EXPECT_EQ(s.journal_rows, 3);
  std::size_t finished = 0;
  for (const auto& r : s.results) finished += r ? 1 : 0;
  EXPECT_EQ(finished, 6U);
  fs::remove(dir("d") / kTrialsJournal);
  EXPECT_EQ(read_sweep_dir(dir("d")).journal_rows, 0);
}

}  // namespace
}  // namespace cac::tasks
