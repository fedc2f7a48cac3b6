// The sweep's work queue: the pending trials in schedule order, handed to a pool of worker
// threads, with the result files rewritten as trials finish and a clock thread for the rest.
#include "tasks/sweep.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "base/error.h"
#include "base/fileio.h"
#include "base/interrupt.h"
#include "tasks/sweep_files.h"
#include "tasks/sweep_lock.h"
#include "tasks/sweep_resume.h"

namespace cac::tasks {

namespace {

using Clock = std::chrono::steady_clock;

// The clock thread's period: result files due under SweepOptions::rewrite_interval_s (by default
// this same half second: quick trials would otherwise spend their time rewriting files, and a
// kill -9 loses at most this much finished work) are written within it, and the progress line
// refreshes at it.
constexpr double kTickS = 0.5;
// The summary files (bootstrap intervals: milliseconds per changed cell) are rewritten at most
// every this many times their last cost, so they take at most about a tenth of the writer's
// time however often trials.csv is rewritten (after every trial under MPI).
constexpr double kSummaryCostFactor = 10.0;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Runs one trial; its errors keep their type (so their exit code) and gain the trial's name,
// which is what one needs to rerun it alone with `cac train`.
TrialRecord run_one(const WorkerTrialFn& trial, int worker, const TrialTask& task) {
  TrialRecord out;
  try {
    out = trial(worker, task);
  } catch (const Interrupted&) {
    throw;  // the whole sweep stops; it is no failure of this trial
  } catch (const UsageError& e) {
    throw UsageError(trial_name(task) + ": " + e.what());
  } catch (const RuntimeFailure& e) {
    throw RuntimeFailure(trial_name(task) + ": " + e.what());
  } catch (const std::exception& e) {
    throw RuntimeFailure(trial_name(task) + ": " + e.what());
  }
  if (out.success() != out.epochs_to_success.has_value() || out.epochs < 0 || out.steps < 0) {
    throw RuntimeFailure(trial_name(task) + " returned an inconsistent result");
  }
  return out;
}

// One run of the queue. Every member after `mu_` is guarded by it.
class SweepQueue {
 public:
  SweepQueue(const SweepPlan& plan, const SweepOptions& options, const WorkerTrialFn& trial,
             SweepResults results, Clock::time_point start)
      : plan_(plan), options_(options), trial_(trial), tasks_(make_tasks(plan)), start_(start) {
    run_.results = std::move(results);
    progress_.total = static_cast<int>(tasks_.size());
    progress_.algo_done.assign(plan.algos.size(), 0);
    progress_.algo_successes.assign(plan.algos.size(), 0);
    progress_.algo_diverged.assign(plan.algos.size(), 0);
    for (std::size_t idx : schedule_order(plan)) {
      if (const auto& r = run_.results[idx]) {
        ++run_.resumed;
        count(idx, *r);
      } else {
        pending_.push_back(idx);
      }
    }
    progress_.done = run_.resumed;
  }

  SweepRun run() {
    {
      const std::lock_guard<std::mutex> g(mu_);
      write_results();
      report();
    }
    run_pool();
    // Also after a failed trial: what finished is kept for --resume.
    if (unwritten_) write_results();
    if (summary_stale_) write_summary();
    if (error_) std::rethrow_exception(error_);
    run_.wall_s = seconds_since(start_);
    return std::move(run_);  // the queue is done with it
  }

 private:
  void count(std::size_t idx, const TrialRecord& r) {
    const std::size_t a = tasks_[idx].algo_index;
    ++progress_.algo_done[a];
    if (r.success()) ++progress_.algo_successes[a];
    if (r.diverged()) ++progress_.algo_diverged[a];
  }

  // trials.csv now, the summary files when due.
  void write_results() {
    write_file_atomic(options_.out / kTrialsCsv, format_trials_csv(plan_, run_.results));
    last_write_ = Clock::now();
    unwritten_ = false;
    summary_stale_ = true;
    write_summary_if_due();
  }

  void write_summary_if_due() {
    const double wait = std::max(options_.rewrite_interval_s, kSummaryCostFactor * summary_cost_s_);
    if (summary_stale_ && seconds_since(last_summary_) >= wait) write_summary();
  }

  void write_summary() {
    const auto t0 = Clock::now();
    const std::filesystem::path& dir = options_.out;
    const SummaryFiles summary =
        format_summary_files(plan_, run_.results, options_.baseline, &summary_cache_);
    write_file_atomic(dir / kSummaryCsv, summary.csv);
    write_file_atomic(dir / kSummaryMd, summary.markdown);
    write_file_atomic(dir / kComparisonCsv, summary.comparison);
    last_summary_ = Clock::now();
    summary_cost_s_ = seconds_since(t0);
    summary_stale_ = false;
  }

  void write_results_if_due() {
    unwritten_ = true;
    if (seconds_since(last_write_) >= options_.rewrite_interval_s) write_results();
  }

  void report() {
    if (!options_.on_progress) return;
    progress_.elapsed_s = seconds_since(start_);
    options_.on_progress(progress_);
  }

  void finished(std::size_t idx, const TrialRecord& out) {
    run_.results[idx] = out;
    ++run_.ran;
    ++progress_.done;
    ++progress_.done_this_run;
    count(idx, out);
    write_results_if_due();
    report();
  }

  void worker(int id) {
    while (true) {
      std::size_t idx = 0;
      {
        const std::lock_guard<std::mutex> g(mu_);
        if (stop_ || next_ == pending_.size()) return;
        idx = pending_[next_++];
        ++progress_.running;
      }
      bool counted = false;  // whether this trial has left progress_.running
      try {
        // Outside the lock: trials run concurrently, each on its own copy of everything.
        const TrialRecord out = run_one(trial_, id, tasks_[idx]);
        const std::lock_guard<std::mutex> g(mu_);
        --progress_.running;
        counted = true;
        finished(idx, out);
      } catch (...) {
        const std::lock_guard<std::mutex> g(mu_);
        if (!counted) --progress_.running;
        if (!error_) error_ = std::current_exception();
        stop_ = true;
        return;
      }
    }
  }

  void run_pool() {
    const std::size_t n_threads =
        std::min(static_cast<std::size_t>(options_.threads), pending_.size());
    std::size_t live_workers = n_threads;
    std::condition_variable workers_done;
    std::vector<std::jthread> pool;
    pool.reserve(n_threads);
    for (std::size_t i = 0; i < n_threads; ++i) {
      pool.emplace_back([&, i] {
        worker(static_cast<int>(i));
        const std::lock_guard<std::mutex> g(mu_);
        if (--live_workers == 0) workers_done.notify_all();
      });
    }
    // Meanwhile this thread keeps time: a result that was not written because it came right
    // after another is written within the interval even if the next trial takes an hour, and
    // the progress line's clock moves during long trials.
    std::unique_lock<std::mutex> lk(mu_);
    const auto tick = std::chrono::duration<double>(kTickS);
    while (!workers_done.wait_for(lk, tick, [&] { return live_workers == 0; })) {
      try {
        if (unwritten_) write_results_if_due();
        write_summary_if_due();
        report();
      } catch (...) {
        if (!error_) error_ = std::current_exception();
        stop_ = true;
      }
    }
    lk.unlock();
    pool.clear();  // joins
  }

  const SweepPlan& plan_;
  const SweepOptions& options_;
  const WorkerTrialFn& trial_;
  const std::vector<TrialTask> tasks_;
  const Clock::time_point start_;     // of run_sweep: the progress line's clock
  std::vector<std::size_t> pending_;  // canonical indices left to run, in schedule order
  std::mutex mu_;
  SweepRun run_;
  SweepProgress progress_;
  std::size_t next_ = 0;  // into pending_
  bool stop_ = false;
  std::exception_ptr error_;
  Clock::time_point last_write_ = Clock::now();
  bool unwritten_ = false;  // results newer than the files
  SummaryCache summary_cache_;
  Clock::time_point last_summary_;  // the epoch at first: the first summary is due at once
  double summary_cost_s_ = 0.0;     // of the last summary write [s]
  bool summary_stale_ = false;      // trials.csv newer than the summary files
};

}  // namespace

SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options, const TrialFn& trial) {
  return run_sweep(plan, options, [&trial](int, const TrialTask& t) { return trial(t); });
}

SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options, const WorkerTrialFn& trial) {
  plan.validate();
  if (options.threads < 1) {
    throw UsageError("--threads: must be >= 1, got " + std::to_string(options.threads));
  }
  const auto start = Clock::now();
  ensure_directory(options.out);
  const DirLock lock(options.out);
  remove_stale_temps(options.out,
                     {kSweepJson, kTrialsCsv, kSummaryCsv, kSummaryMd, kComparisonCsv, kFigurePng});
  SweepQueue queue(plan, options, trial, open_sweep(plan, options.out, options.resume), start);
  return queue.run();
}

}  // namespace cac::tasks
