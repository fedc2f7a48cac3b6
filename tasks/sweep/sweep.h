// The Figure 2 sweep engine: algorithms × time steps × trial indices run on a thread pool, each
// finished trial appended to a journal at once, canonical CSV files rewritten atomically from it,
// and resume from its own files. It knows nothing of
// the cart-pole: the caller passes the trial as a function, so tests can run it on a fake.
// The plan is in sweep_plan.h, seeds in sweep_seeds.h, statistics in sweep_stats.h, the result
// files in sweep_files.h, the journal in sweep_journal.h, the resume check in sweep_resume.h
// and the directory lock in sweep_lock.h.
#pragma once

#include <cstddef>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cac/tasks/sweep/sweep_plan.h"

namespace cac::tasks {

// Counts for a progress line, passed after every finished trial and every half second.
struct SweepProgress {
  int total = 0;                    // trials in the plan
  int done = 0;                     // finished, including those found on resume
  int done_this_run = 0;            // finished by this process
  int running = 0;                  // in flight now (at most one per worker slot)
  double elapsed_s = 0.0;           // since this run started
  std::vector<int> algo_done;       // per algo, finished trials
  std::vector<int> algo_successes;  // per algo, successful trials
  std::vector<int> algo_diverged;   // per algo, diverged trials
};

// Runs one trial. Called concurrently from worker threads, one call per task; may throw
// (the sweep then stops handing out work, lets running trials finish and rethrows).
using TrialFn = std::function<TrialRecord(const TrialTask&)>;

// What a worker sees of the sweep: trials to take and their records to hand back. Thread-safe;
// every call costs the same however many trials the sweep has finished.
class TrialQueue {
 public:
  // Up to `n` trials to run next, as canonical indices in schedule order; empty when none are
  // left or the sweep is stopping (a trial failed, or SIGINT/SIGTERM arrived).
  virtual std::vector<std::size_t> take(std::size_t n) = 0;
  virtual const TrialTask& task(std::size_t index) const = 0;
  // A finished trial: checked (RuntimeFailure naming it if inconsistent), appended to the
  // journal, counted. Once it returns, a crash of the process no longer loses the trial.
  virtual void finished(std::size_t index, const TrialRecord& record) = 0;
  // `n` taken trials that will not be run (the sweep stops): left for --resume.
  virtual void dropped(std::size_t n) = 0;
  // Stops the sweep with this error (the first one wins), as a worker's exception does.
  virtual void fail(std::exception_ptr error) = 0;
  virtual bool stopping() const = 0;

 protected:
  TrialQueue() = default;
  ~TrialQueue() = default;
  TrialQueue(const TrialQueue&) = default;
  TrialQueue& operator=(const TrialQueue&) = default;
};

// One worker, run on a thread of its own: takes trials until take() returns none and returns
// once every trial it took is finished or dropped. An exception stops the sweep (as fail()).
using Worker = std::function<void(TrialQueue& queue)>;

// The worker that runs `trial` on its own thread, one trial at a time; a trial's error keeps
// its type and gains the trial's name and seed (what `cac train` needs to rerun it alone).
Worker trial_worker(const TrialFn& trial);

struct SweepOptions {
  std::filesystem::path out;  // DIR: sweep.json, trials.csv, summary.csv, summary.md
  bool resume = false;
  // The reference of summary.md's and comparison.csv's comparisons (empty: the first algo).
  // A reporting choice, not part of the plan: it changes no trial.
  std::string baseline;
  int threads = 1;  // worker threads (capped at the number of trials left); with workers given
                    // explicitly, the slots they run trials on (the progress line's cap)
  // trials.csv and the summaries are rewritten at most this often [s] (and always at the end),
  // and less often when rewriting them takes longer than kMaxRewriteShare of the time.
  // Finished trials are safe in the journal as they finish, so this only sets how fresh the
  // readable files are.
  double rewrite_interval_s = 0.5;
  std::function<void(const SweepProgress&)> on_progress;  // called under the results lock
};

// What coordinating the sweep cost the process that owns DIR (`cac sweep --stats`).
struct SweepCosts {
  double record_s = 0.0;   // in TrialQueue::finished: lock, journal append, counts [s, total]
  int rewrites = 0;        // rewrites of trials.csv and the summaries
  double rewrite_s = 0.0;  // their time [s, total]
  // The MPI transport's (sweep_mpi.h), zero without it:
  double dispatch_busy_s = 0.0;  // rank 0's dispatcher thread, awake [s, total, records incl.]
  long long messages = 0;        // sent and received by it
  long long handouts = 0;        // times a remote slot ran out of work and waited for more
  double handout_wait_s = 0.0;   // their total wait [s]
  double remote_run_s = 0.0;     // trial time on remote slots [s, total]
  long long remote_trials = 0;   // trials run on remote slots
};

struct SweepRun {
  SweepResults results;  // complete for every task
  int resumed = 0;       // trials found finished in DIR (trials.csv and the journal)
  int ran = 0;           // trials run by this call
  double wall_s = 0.0;   // wall-clock time of this call [s]
  SweepCosts costs;
};

// `cac sweep --stats`' line (no newline): the costs per trial run now; `mpi` adds the
// transport's.
std::string costs_text(const SweepRun& run, bool mpi);

// At most this share of the wall time goes to rewriting trials.csv and the summaries: a
// rewrite that took t seconds is followed by none for t / kMaxRewriteShare seconds, so a sweep
// of 16,000 quick trials does not spend its time formatting rows it formatted before.
inline constexpr double kMaxRewriteShare = 0.05;

// Runs the plan into options.out, started or resumed as open_sweep (sweep_resume.h) says: the
// trials in trials.csv and the journal are kept, not rerun. A second sweep running on the same
// DIR is refused (DirLock). Each finished trial is appended to DIR/trials.journal.csv at once
// (sweep_journal.h); trials.csv, summary.csv and summary.md are rewritten atomically from time
// to time (options.rewrite_interval_s) and always before returning or rethrowing, after which
// the journal is removed. So a kill -9 loses only the trials that were running. Throws
// UsageError / RuntimeFailure, or what `trial` throws (after the trials already running have
// finished and been written).
SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options, const TrialFn& trial);
// The same with the workers given: each runs on its own thread (a transport that forwards
// trials to other processes, sweep_mpi.h, is one).
SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options,
                   const std::vector<Worker>& workers);

}  // namespace cac::tasks
