// Tests of the trials journal (tasks/sweep/sweep_journal.cpp): appends are trials.csv rows, a cut
// last line is ignored and dropped, rows already in trials.csv are taken once, contradictions and
// rows of another sweep are refused.
#include "cac/tasks/sweep/sweep_journal.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

// Trial `index`'s row, with a fixed wall time (the fake trial's own varies from call to call).
std::string row(const SweepPlan& p, std::size_t index) {
  constexpr double kWallS = 0.25;
  const TrialTask t = make_tasks(p).at(index);
  TrialRecord r = fake_trial(t);
  r.wall_s = kWallS;
  return format_trial_row(t, r);
}

TEST_F(SweepDir, JournalRowsReadBackAsTheirTrials) {
  const SweepPlan p = small_plan();
  fs::create_directories(dir("j"));
  {
    TrialJournal j(dir("j") / kTrialsJournal);
    j.append(row(p, 4));
    j.append(row(p, 0));
  }
  const std::string text = read_file(dir("j") / kTrialsJournal);
  EXPECT_EQ(text, trials_csv_header() + row(p, 4) + row(p, 0));
  SweepResults r(p.tasks());
  EXPECT_EQ(merge_journal(p, text, "j", r), 2);
  ASSERT_TRUE(r[4].has_value());
  ASSERT_TRUE(r[0].has_value());
  EXPECT_FALSE(r[1].has_value());
  const TrialRecord want = fake_trial(make_tasks(p)[4]);
  EXPECT_EQ(r[4]->epochs, want.epochs);
  EXPECT_EQ(r[4]->outcome, want.outcome);
}

TEST_F(SweepDir, CutLastLineIsIgnoredAndDroppedBeforeAppending) {
  const SweepPlan p = small_plan();
  fs::create_directories(dir("j"));
  const std::string cut = row(p, 2).substr(0, 7);
  write_file_atomic(dir("j") / kTrialsJournal, trials_csv_header() + row(p, 1) + cut);
  SweepResults r(p.tasks());
  EXPECT_EQ(merge_journal(p, read_file(dir("j") / kTrialsJournal), "j", r), 1);
  {
    TrialJournal j(dir("j") / kTrialsJournal);  // reopened: the cut line goes
    j.append(row(p, 3));
  }
  EXPECT_EQ(read_file(dir("j") / kTrialsJournal), trials_csv_header() + row(p, 1) + row(p, 3));
  // A journal created but never written, or cut inside its header, holds nothing.
  SweepResults none(p.tasks());
  EXPECT_EQ(merge_journal(p, "", "j", none), 0);
  EXPECT_EQ(merge_journal(p, trials_csv_header().substr(0, 5), "j", none), 0);
}

TEST_F(SweepDir, RowsAlreadyInTrialsCsvCountOnceAndContradictionsAreRefused) {
  const SweepPlan p = small_plan();
  SweepResults r = parse_trials_csv(p, trials_csv_header() + row(p, 5), "trials.csv");
  EXPECT_EQ(merge_journal(p, trials_csv_header() + row(p, 5) + row(p, 6), "j", r), 1);
  // The same trial with another outcome: the folder mixes two runs that disagree.
  TrialTask t = make_tasks(p)[5];
  TrialRecord other = fake_trial(t);
  other.epochs += 1;
  other.steps += 1;
  if (other.epochs_to_success) other.epochs_to_success = other.epochs;
  EXPECT_THROW(merge_journal(p, trials_csv_header() + format_trial_row(t, other), "j", r),
               UsageError);
}

TEST_F(SweepDir, JournalOfAnotherSweepOrFormatIsRefused) {
  const SweepPlan p = small_plan();
  SweepResults r(p.tasks());
  EXPECT_THROW(merge_journal(p, "algo,dt\ncac,0.01\n", "j", r), UsageError);
  SweepPlan q = p;
  q.seed = 8;  // every seed differs
  EXPECT_THROW(merge_journal(q, trials_csv_header() + row(p, 0), "j", r), UsageError);
  try {
    merge_journal(p, trials_csv_header() + row(p, 0) + "cac,0.02,0,1\n", "FILE", r);
    ADD_FAILURE() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("FILE line 3"), std::string::npos) << e.what();
  }
}

// `cac summarize` of a stopped sweep's trials.csv: the journal's rows that the file lacks are
// added once, marked as the journal's (for messages), and a contradiction is refused.
TEST(SweepJournalStored, RowsTheFileLacksAreAddedOnce) {
  const SweepPlan p = small_plan();
  std::vector<StoredTrial> rows = parse_stored_trials(trials_csv_header() + row(p, 0), "t.csv");
  const std::string journal = trials_csv_header() + row(p, 0) + row(p, 3) + row(p, 3) +
                              row(p, 5).substr(0, 9);  // the last append cut
  EXPECT_EQ(merge_stored_journal(journal, "j.csv", rows), 1);
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_FALSE(rows[0].from_journal);
  EXPECT_TRUE(rows[1].from_journal);
  EXPECT_EQ(rows[1].line, 3);
  EXPECT_EQ(rows[1].trial, make_tasks(p)[3].trial);
  TrialTask t = make_tasks(p)[0];
  TrialRecord other = fake_trial(t);
  other.epochs += 1;
  if (other.epochs_to_success) other.epochs_to_success = other.epochs;
  other.steps = other.epochs * 100;
  try {
    merge_stored_journal(trials_csv_header() + format_trial_row(t, other), "j.csv", rows);
    ADD_FAILURE() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).find("j.csv line 2: trial "), 0U) << e.what();
  }
}

TEST_F(SweepDir, RemoveDeletesTheJournal) {
  fs::create_directories(dir("j"));
  TrialJournal j(dir("j") / kTrialsJournal);
  EXPECT_TRUE(fs::exists(dir("j") / kTrialsJournal));
  j.remove();
  EXPECT_FALSE(fs::exists(dir("j") / kTrialsJournal));
}

}  // namespace
}  // namespace cac::tasks
