// The Figure 2 sweep engine: algorithms × time steps × trial indices run on a thread pool, with
// canonical, atomically rewritten CSV output and resume from its own files. It knows nothing of
// the cart-pole: the caller passes the trial as a function, so tests can run it on a fake.
// The plan is in sweep_plan.h, seeds in sweep_seeds.h, statistics in sweep_stats.h, the result
// files in sweep_files.h, the resume check in sweep_resume.h and the directory lock in
// sweep_lock.h.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tasks/sweep_plan.h"

namespace cac::tasks {

// Counts for a progress line, passed after every finished trial.
struct SweepProgress {
  int total = 0;                    // trials in the plan
  int done = 0;                     // finished, including those found on resume
  int done_this_run = 0;            // finished by this process
  int running = 0;                  // in flight now
  double elapsed_s = 0.0;           // since this run started
  std::vector<int> algo_done;       // per algo, finished trials
  std::vector<int> algo_successes;  // per algo, successful trials
  std::vector<int> algo_diverged;   // per algo, diverged trials
};

// Runs one trial. Called concurrently from worker threads, one call per task; may throw
// (the sweep then stops handing out work, lets running trials finish and rethrows).
using TrialFn = std::function<TrialRecord(const TrialTask&)>;
// The same, told which worker thread (0 .. threads-1) calls it: a transport that maps worker
// threads to remote processes (sweep_mpi.h) needs to know whose trial it is.
using WorkerTrialFn = std::function<TrialRecord(int worker, const TrialTask&)>;

struct SweepOptions {
  std::filesystem::path out;  // DIR: sweep.json, trials.csv, summary.csv, summary.md
  bool resume = false;
  // The reference of summary.md's and comparison.csv's comparisons (empty: the first algo).
  // A reporting choice, not part of the plan: it changes no trial.
  std::string baseline;
  int threads = 1;  // worker threads (capped at the number of trials left)
  // Result files are rewritten at most this often [s] (and always at the end). 0 = after every
  // trial: an MPI job whose rank 0 is killed when another rank dies loses no finished trial.
  double rewrite_interval_s = 0.5;
  std::function<void(const SweepProgress&)> on_progress;  // called under the results lock
};

struct SweepRun {
  SweepResults results;  // complete for every task
  int resumed = 0;       // trials found finished in DIR/trials.csv
  int ran = 0;           // trials run by this call
  double wall_s = 0.0;   // wall-clock time of this call [s]
};

// Runs the plan into options.out, started or resumed as open_sweep (sweep_resume.h) says: the
// trials in trials.csv are kept, not rerun. A second sweep running on the same DIR is refused
// (DirLock). trials.csv, summary.csv and summary.md are rewritten atomically as trials finish
// (at most every half second, and always before returning or rethrowing), so a kill -9 loses
// only the trials of the last half second. Throws UsageError / RuntimeFailure, or what `trial`
// throws (after the trials already running have finished and been written).
SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options, const TrialFn& trial);
SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options, const WorkerTrialFn& trial);

}  // namespace cac::tasks
