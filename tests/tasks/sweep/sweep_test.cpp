// Tests of the sweep's work queue (tasks/sweep/sweep.cpp) on a fake trial: thread-count
// determinism, resume after an interruption (also from the journal), growth, the lock, timely
// writes, workers that take batches, and inconsistent results.
#include "cac/tasks/sweep/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_journal.h"
#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

TEST_F(SweepDir, ThreadCountDoesNotChangeResults) {
  const SweepPlan p = small_plan();
  const SweepRun one = run_sweep(p, opts(dir("t1"), 1), fake_trial);
  const SweepRun four = run_sweep(p, opts(dir("t4"), 4), fake_trial);
  EXPECT_EQ(one.ran, 24);
  EXPECT_EQ(four.ran, 24);
  const std::string a = read_file(dir("t1") / kTrialsCsv);
  const std::string b = read_file(dir("t4") / kTrialsCsv);
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 25);
  EXPECT_EQ(without_wall(a), without_wall(b));
  EXPECT_EQ(read_file(dir("t1") / kSummaryCsv), read_file(dir("t4") / kSummaryCsv));
  EXPECT_EQ(read_file(dir("t1") / kSweepJson), read_file(dir("t4") / kSweepJson));
}

TEST_F(SweepDir, ResumeAfterInterruptionRunsOnlyTheMissingTrials) {
  const SweepPlan p = small_plan();
  run_sweep(p, opts(dir("full"), 2), fake_trial);

  // Interrupt: the 10th trial to start throws, as a crash would stop the process.
  std::atomic<int> calls{0};
  const TrialFn crashing = [&](const TrialTask& t) {
    if (++calls == 10) throw RuntimeFailure("simulated crash");
    return fake_trial(t);
  };
  try {
    run_sweep(p, opts(dir("cut"), 2), crashing);
    ADD_FAILURE() << "expected RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    // The error names the trial, with its seed, to rerun it alone.
    EXPECT_NE(std::string(e.what()).find(" (seed "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("): simulated crash"), std::string::npos) << e.what();
  }
  const std::string partial = read_file(dir("cut") / kTrialsCsv);
  const auto rows = std::count(partial.begin(), partial.end(), '\n') - 1;
  EXPECT_GE(rows, 8);
  EXPECT_LT(rows, 24);

  std::atomic<int> resumed_calls{0};
  const TrialFn counting = [&](const TrialTask& t) {
    ++resumed_calls;
    return fake_trial(t);
  };
  const SweepRun r = run_sweep(p, opts(dir("cut"), 3, true), counting);
  EXPECT_EQ(r.resumed, rows);
  EXPECT_EQ(r.ran, 24 - rows);
  EXPECT_EQ(resumed_calls.load(), 24 - rows);
  EXPECT_EQ(without_wall(read_file(dir("cut") / kTrialsCsv)),
            without_wall(read_file(dir("full") / kTrialsCsv)));
  EXPECT_EQ(read_file(dir("cut") / kSummaryCsv), read_file(dir("full") / kSummaryCsv));

  // Resuming a finished sweep runs nothing and changes nothing.
  const std::string done = read_file(dir("cut") / kTrialsCsv);
  const SweepRun again = run_sweep(p, opts(dir("cut"), 2, true), counting);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(read_file(dir("cut") / kTrialsCsv), done);
}

TEST_F(SweepDir, ResumeFromTruncatedTrialsCsv) {
  const SweepPlan p = small_plan();
  run_sweep(p, opts(dir("full"), 2), fake_trial);
  fs::create_directories(dir("cut"));
  fs::copy_file(dir("full") / kSweepJson, dir("cut") / kSweepJson);
  const std::string full = read_file(dir("full") / kTrialsCsv);
  std::size_t pos = 0;
  for (int i = 0; i < 6; ++i) pos = full.find('\n', pos) + 1;  // header + 5 rows
  write_file_atomic(dir("cut") / kTrialsCsv, full.substr(0, pos));
  write_file_atomic(dir("cut") / (std::string(kTrialsCsv) + ".tmp.1.2"), "stale");
  const SweepRun r = run_sweep(p, opts(dir("cut"), 2, true), fake_trial);
  EXPECT_EQ(r.resumed, 5);
  EXPECT_EQ(without_wall(read_file(dir("cut") / kTrialsCsv)), without_wall(full));
  EXPECT_FALSE(fs::exists(dir("cut") / (std::string(kTrialsCsv) + ".tmp.1.2")));
}

// The refusals themselves are open_sweep's (sweep_resume_test.cpp); here, that the sweep asks.
TEST_F(SweepDir, RefusesExistingSweepWithoutResumeAndMismatchedResume) {
  const SweepPlan p = small_plan();
  run_sweep(p, opts(dir("d"), 2), fake_trial);
  EXPECT_THROW(run_sweep(p, opts(dir("d"), 2), fake_trial), UsageError);
  SweepPlan other = p;
  other.max_epochs = 61;
  EXPECT_THROW(run_sweep(other, opts(dir("d"), 2, true), fake_trial), UsageError);
  // --resume on an empty directory simply starts the sweep.
  EXPECT_EQ(run_sweep(p, opts(dir("fresh"), 2, true), fake_trial).ran, 24);
}

TEST_F(SweepDir, ResumeWithMoreTrialsGrowsTheSweep) {
  SweepPlan p = small_plan();
  run_sweep(p, opts(dir("grown"), 2), fake_trial);
  p.trials = 6;
  const SweepRun r = run_sweep(p, opts(dir("grown"), 2, true), fake_trial);
  EXPECT_EQ(r.resumed, 24);
  EXPECT_EQ(r.ran, 12);
  run_sweep(p, opts(dir("direct"), 2), fake_trial);
  EXPECT_EQ(without_wall(read_file(dir("grown") / kTrialsCsv)),
            without_wall(read_file(dir("direct") / kTrialsCsv)));
  EXPECT_EQ(read_file(dir("grown") / kSweepJson), read_file(dir("direct") / kSweepJson));
  EXPECT_EQ(read_file(dir("grown") / kSummaryCsv), read_file(dir("direct") / kSummaryCsv));
}

TEST_F(SweepDir, SecondSweepOnTheSameDirIsRefused) {
  std::atomic<bool> started{false};
  std::atomic<bool> release{false};
  const TrialFn waiting = [&](const TrialTask& t) {
    started = true;
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return fake_trial(t);
  };
  SweepPlan p = small_plan();
  p.trials = 1;
  std::thread first([&] { run_sweep(p, opts(dir("d"), 1), waiting); });
  while (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  try {
    run_sweep(p, opts(dir("d"), 1, true), fake_trial);
    ADD_FAILURE() << "expected UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("another cac sweep"), std::string::npos) << e.what();
  }
  release = true;
  first.join();
}

TEST_F(SweepDir, FinishedTrialIsWrittenWhileAnotherStillRuns) {
  // One trial returns at once, right after the initial write (so its own write is deferred by
  // the rate limit); the other blocks. The first must still reach trials.csv, where a kill -9
  // would not lose it.
  SweepPlan p = small_plan();
  p.algos = {"cac"};
  p.dts = {0.01};
  p.trials = 2;
  std::atomic<bool> release{false};
  const TrialFn one_blocks = [&](const TrialTask& t) {
    while (t.trial == 1 && !release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return fake_trial(t);
  };
  std::thread sweep([&] { run_sweep(p, opts(dir("d"), 2), one_blocks); });
  constexpr int kWaitMs = 5000;  // ten rewrite intervals: generous on a loaded machine
  std::string csv;
  for (int ms = 0; ms < kWaitMs; ms += 10) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (fs::exists(dir("d") / kTrialsCsv)) csv = read_file(dir("d") / kTrialsCsv);
    if (std::count(csv.begin(), csv.end(), '\n') == 2) break;
  }
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << csv;  // header + trial 0
  release = true;
  sweep.join();
}

// DIR's finished trials as --resume sees them: trials.csv and the journal.
SweepResults finished_in(const SweepPlan& p, const fs::path& d) {
  SweepResults r = fs::exists(d / kTrialsCsv)
                       ? parse_trials_csv(p, read_file(d / kTrialsCsv), "trials.csv")
                       : SweepResults(p.tasks());
  if (fs::exists(d / kTrialsJournal)) {
    merge_journal(p, read_file(d / kTrialsJournal), "journal", r);
  }
  return r;
}

std::size_t count(const SweepResults& r) {
  return static_cast<std::size_t>(
      std::count_if(r.begin(), r.end(), [](const auto& x) { return x.has_value(); }));
}

TEST_F(SweepDir, EveryFinishedTrialIsOnDiskBeforeTheNextStarts) {
  // On one thread, trial number k of the run starts after the k before it finished: they must
  // all be on disk by then (in the journal, if trials.csv was not rewritten since), so a
  // kill -9 at any moment loses only the running trial.
  const SweepPlan p = small_plan();
  SweepOptions o = opts(dir("z"), 1);
  o.rewrite_interval_s = 60.0;  // trials.csv only at the start and the end
  std::size_t started = 0;
  bool all_on_disk = true;
  const TrialFn check = [&](const TrialTask& t) {
    if (count(finished_in(p, dir("z"))) != started++) all_on_disk = false;
    return fake_trial(t);
  };
  run_sweep(p, o, check);
  EXPECT_TRUE(all_on_disk);
  EXPECT_EQ(started, p.tasks());
  // At the end trials.csv holds every trial and the journal is gone.
  EXPECT_FALSE(fs::exists(dir("z") / kTrialsJournal));
  EXPECT_EQ(count(parse_trials_csv(p, read_file(dir("z") / kTrialsCsv), "t")), p.tasks());
}

TEST_F(SweepDir, ResumeReadsTheJournalOfAKilledSweep) {
  // A sweep killed after some trials: trials.csv rewritten after the first 3 only, the journal
  // holding those and 4 more, its last append cut. --resume keeps the 7 and runs the rest.
  const SweepPlan p = small_plan();
  run_sweep(p, opts(dir("full"), 2), fake_trial);
  const std::string full = read_file(dir("full") / kTrialsCsv);
  std::vector<std::string> rows;
  for (std::size_t pos = full.find('\n') + 1; pos < full.size();) {
    const std::size_t end = full.find('\n', pos) + 1;
    rows.push_back(full.substr(pos, end - pos));
    pos = end;
  }
  fs::create_directories(dir("cut"));
  fs::copy_file(dir("full") / kSweepJson, dir("cut") / kSweepJson);
  write_file_atomic(dir("cut") / kTrialsCsv, trials_csv_header() + rows[0] + rows[1] + rows[2]);
  std::string journal = trials_csv_header();
  for (const std::size_t i : {6, 1, 0, 2, 9, 4, 3}) journal += rows[i];  // finishing order
  journal += rows[5].substr(0, rows[5].size() / 2);                      // cut by a crash
  write_file_atomic(dir("cut") / kTrialsJournal, journal);
  std::size_t calls = 0;
  const TrialFn counting = [&](const TrialTask& t) {
    ++calls;
    return fake_trial(t);
  };
  const SweepRun r = run_sweep(p, opts(dir("cut"), 1, true), counting);
  EXPECT_EQ(r.resumed, 7);
  EXPECT_EQ(calls, p.tasks() - 7);
  EXPECT_EQ(without_wall(read_file(dir("cut") / kTrialsCsv)), without_wall(full));
  EXPECT_EQ(read_file(dir("cut") / kSummaryCsv), read_file(dir("full") / kSummaryCsv));
  EXPECT_FALSE(fs::exists(dir("cut") / kTrialsJournal));
}

TEST_F(SweepDir, AJournalAloneMarksTheDirAsASweep) {
  const SweepPlan p = small_plan();
  fs::create_directories(dir("j"));
  write_file_atomic(dir("j") / kTrialsJournal, trials_csv_header());
  EXPECT_THROW(run_sweep(p, opts(dir("j"), 1), fake_trial), UsageError);
}

TEST_F(SweepDir, WorkersThatTakeBatchesGiveTheSameFiles) {
  // A worker standing for a transport: takes 5 trials at a time, runs them, hands each back.
  const SweepPlan p = small_plan();
  const Worker batches = [](TrialQueue& q) {
    while (true) {
      const std::vector<std::size_t> next = q.take(5);
      if (next.empty()) return;
      for (const std::size_t i : next) q.finished(i, fake_trial(q.task(i)));
    }
  };
  SweepOptions o = opts(dir("b"), 3);
  const SweepRun run =
      run_sweep(p, o, std::vector<Worker>{batches, batches, trial_worker(fake_trial)});
  EXPECT_EQ(run.ran, static_cast<int>(p.tasks()));
  run_sweep(p, opts(dir("t"), 1), fake_trial);
  EXPECT_EQ(without_wall(read_file(dir("b") / kTrialsCsv)),
            without_wall(read_file(dir("t") / kTrialsCsv)));
  EXPECT_EQ(read_file(dir("b") / kSummaryMd), read_file(dir("t") / kSummaryMd));
}

TEST_F(SweepDir, AWorkerThatFailsStopsTheSweepAndKeepsWhatFinished) {
  const SweepPlan p = small_plan();
  const Worker failing = [](TrialQueue& q) {
    const std::vector<std::size_t> next = q.take(3);
    q.finished(next[0], fake_trial(q.task(next[0])));
    q.dropped(2);
    throw RuntimeFailure("transport lost");
  };
  EXPECT_THROW(run_sweep(p, opts(dir("f"), 1), std::vector<Worker>{failing}), RuntimeFailure);
  EXPECT_EQ(count(finished_in(p, dir("f"))), 1U);
  EXPECT_FALSE(fs::exists(dir("f") / kTrialsJournal));  // trials.csv was written at the end
}

TEST_F(SweepDir, InconsistentTrialResultIsARuntimeFailure) {
  const TrialFn broken = [](const TrialTask&) {
    TrialRecord o;
    o.outcome = TrialOutcome::Success;  // but no epochs_to_success
    return o;
  };
  EXPECT_THROW(run_sweep(small_plan(), opts(dir("b"), 2), broken), RuntimeFailure);
}

}  // namespace
}  // namespace cac::tasks
