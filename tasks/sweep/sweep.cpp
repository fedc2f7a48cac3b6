// The sweep's work queue: the pending trials in schedule order, taken by worker threads (or by a
// transport for other processes), each finished trial appended to the journal at once, and a
// clock thread that rewrites the readable files now and then and keeps the progress line alive.
#include "cac/tasks/sweep/sweep.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <iomanip>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/base/interrupt.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_journal.h"
#include "cac/tasks/sweep/sweep_lock.h"
#include "cac/tasks/sweep/sweep_report.h"
#include "cac/tasks/sweep/sweep_resume.h"

namespace cac::tasks {

namespace {

using Clock = std::chrono::steady_clock;

// The clock thread's period [s]: the progress line's clock moves at it, a signal is noticed
// within it by workers that only wait (the MPI transport), and the files due for a rewrite
// are rewritten within it. A shorter SweepOptions::rewrite_interval_s shortens it, down to
// kShortestTickS (tests).
constexpr double kTickS = 0.5;
constexpr double kShortestTickS = 0.01;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// Runs one trial; its errors keep their type (so their exit code) and gain the trial's name,
// which is what one needs to rerun it alone with `cac train`.
TrialRecord run_one(const TrialFn& trial, const TrialTask& task) {
  try {
    return trial(task);
  } catch (const Interrupted&) {
    throw;  // the whole sweep stops; it is no failure of this trial
  } catch (const UsageError& e) {
    throw UsageError(trial_name(task) + ": " + e.what());
  } catch (const RuntimeFailure& e) {
    throw RuntimeFailure(trial_name(task) + ": " + e.what());
  } catch (const std::exception& e) {
    throw RuntimeFailure(trial_name(task) + ": " + e.what());
  }
}

}  // namespace

Worker trial_worker(const TrialFn& trial) {
  return [&trial](TrialQueue& queue) {
    while (true) {
      const std::vector<std::size_t> next = queue.take(1);
      if (next.empty()) return;
      TrialRecord out;
      try {
        out = run_one(trial, queue.task(next[0]));
      } catch (...) {
        queue.dropped(1);
        throw;
      }
      queue.finished(next[0], out);
    }
  };
}

namespace {

// One run of the queue. Every member after `mu_` is guarded by it.
class SweepQueue final : public TrialQueue {
 public:
  SweepQueue(const SweepPlan& plan, const SweepOptions& options, SweepResults results,
             Clock::time_point start)
      : plan_(plan),
        options_(options),
        tasks_(make_tasks(plan)),
        start_(start),
        journal_(options.out / kTrialsJournal) {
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

  SweepQueue(const SweepQueue&) = delete;
  SweepQueue& operator=(const SweepQueue&) = delete;
  ~SweepQueue() = default;

  SweepRun run(const std::vector<Worker>& workers) {
    write_results(snapshot());
    {
      const std::lock_guard<std::mutex> g(mu_);
      report();
    }
    try {
      run_pool(workers);
    } catch (...) {
      fail(std::current_exception());
    }
    // Also after a failed trial, a signal or threads that could not start: what finished is
    // kept for --resume, and the readable files never show fewer trials than the journal holds.
    // Only once trials.csv holds every finished trial may the journal go.
    write_results(snapshot());
    journal_.remove();
    if (error_) std::rethrow_exception(error_);
    run_.wall_s = seconds_since(start_);
    return std::move(run_);  // the queue is done with it
  }

  std::vector<std::size_t> take(std::size_t n) override {
    const std::lock_guard<std::mutex> g(mu_);
    if (!stop_ && interrupt_signal() != 0)
      stop_with(std::make_exception_ptr(Interrupted(interrupt_signal())));
    if (stop_) return {};
    const std::size_t k = std::min(n, pending_.size() - next_);
    std::vector<std::size_t> out(pending_.begin() + static_cast<std::ptrdiff_t>(next_),
                                 pending_.begin() + static_cast<std::ptrdiff_t>(next_ + k));
    next_ += k;
    in_flight_ += k;
    return out;
  }

  const TrialTask& task(std::size_t index) const override { return tasks_.at(index); }

  void finished(std::size_t index, const TrialRecord& out) override {
    const TrialTask& t = tasks_.at(index);
    // What --resume, compare and summarize would refuse to read is refused as it is made.
    if (const auto why = record_inconsistency(out, plan_.max_epochs)) {
      dropped(1);
      throw RuntimeFailure(trial_name(t) + " returned an inconsistent result: " + *why);
    }
    const auto t0 = Clock::now();
    const std::string row = format_trial_row(t, out);  // outside the lock
    const std::lock_guard<std::mutex> g(mu_);
    --in_flight_;
    if (run_.results[index]) throw RuntimeFailure(trial_name(t) + " finished twice");
    journal_.append(row);  // from here on a crash no longer loses it
    run_.results[index] = out;
    ++run_.ran;
    ++progress_.done;
    ++progress_.done_this_run;
    count(index, out);
    unwritten_ = true;
    report();
    run_.costs.record_s += seconds_since(t0);
  }

  void dropped(std::size_t n) override {
    const std::lock_guard<std::mutex> g(mu_);
    in_flight_ -= std::min(n, in_flight_);
  }

  void fail(std::exception_ptr error) override {
    const std::lock_guard<std::mutex> g(mu_);
    stop_with(std::move(error));
  }

  bool stopping() const override {
    const std::lock_guard<std::mutex> g(mu_);
    return stop_;
  }

  std::size_t pending() const { return pending_.size(); }

 private:
  void stop_with(std::exception_ptr error) {
    if (!error_) error_ = std::move(error);
    stop_ = true;
  }

  void count(std::size_t idx, const TrialRecord& r) {
    const std::size_t a = tasks_[idx].algo_index;
    ++progress_.algo_done[a];
    if (r.success()) ++progress_.algo_successes[a];
    if (r.diverged()) ++progress_.algo_diverged[a];
  }

  SweepResults snapshot() {
    const std::lock_guard<std::mutex> g(mu_);
    unwritten_ = false;
    return run_.results;
  }

  // The readable files from a snapshot, outside the lock (only the clock thread, or run()
  // before and after it, writes them), with the pause that keeps rewriting cheap.
  void write_results(const SweepResults& results) {
    const auto t0 = Clock::now();
    const std::filesystem::path& dir = options_.out;
    write_file_atomic(dir / kTrialsCsv, format_trials_csv(plan_, results));
    // The summaries' bootstrap intervals cost milliseconds per cell: only the cells that gained
    // trials since the last write are recomputed (summary_cache_).
    const SummaryFiles summary =
        format_summary_files(plan_, results, options_.baseline, &summary_cache_);
    write_file_atomic(dir / kSummaryCsv, summary.csv);
    write_file_atomic(dir / kSummaryMd, summary.markdown);
    write_file_atomic(dir / kComparisonCsv, summary.comparison);
    const double took = seconds_since(t0);
    {
      const std::lock_guard<std::mutex> g(mu_);
      ++run_.costs.rewrites;
      run_.costs.rewrite_s += took;
    }
    next_write_ =
        Clock::now() + seconds(std::max(options_.rewrite_interval_s, took / kMaxRewriteShare));
  }

  void report() {
    if (!options_.on_progress) return;
    progress_.elapsed_s = seconds_since(start_);
    progress_.running =
        static_cast<int>(std::min(in_flight_, static_cast<std::size_t>(options_.threads)));
    options_.on_progress(progress_);
  }

  void run_pool(const std::vector<Worker>& workers) {
    std::size_t live_workers = workers.size();
    std::condition_variable workers_done;
    std::condition_variable start;
    bool go = false;  // every thread is made: the workers may start
    std::vector<std::jthread> pool;
    pool.reserve(workers.size());
    try {
      for (const Worker& w : workers) {
        pool.emplace_back([&, this] {
          {
            std::unique_lock<std::mutex> lk(mu_);
            start.wait(lk, [&] { return go; });
          }
          try {
            w(*this);
          } catch (...) {
            fail(std::current_exception());
          }
          const std::lock_guard<std::mutex> g(mu_);
          if (--live_workers == 0) workers_done.notify_all();
        });
      }
    } catch (...) {
      // Not all threads could be made (a process limit): no trial has run yet, and none does,
      // rather than a sweep on fewer threads than asked for or a failure after hours of work.
      // The threads made see the sweep stopping and return at once.
      std::string why = "unknown error";
      try {
        throw;
      } catch (const std::exception& e) {
        why = e.what();
      } catch (...) {
      }
      {
        const std::lock_guard<std::mutex> g(mu_);
        const std::string most = std::to_string(std::max<std::size_t>(1, pool.size()));
        stop_with(std::make_exception_ptr(RuntimeFailure(
            "--threads " + std::to_string(options_.threads) + ": only " +
            std::to_string(pool.size()) + " of the " + std::to_string(workers.size()) +
            " worker threads needed could be started (" + why +
            "); no trial was run (give --threads " + most + " or fewer)")));
        go = true;
      }
      start.notify_all();
      pool.clear();  // joins
      return;
    }
    {
      const std::lock_guard<std::mutex> g(mu_);
      go = true;
    }
    start.notify_all();
    // Meanwhile this thread keeps time: the readable files follow the journal within the
    // rewrite interval even if the next trial takes an hour, a signal stops workers that are
    // only waiting, and the progress line's clock moves during long trials.
    const auto tick = std::chrono::duration<double>(
        std::clamp(options_.rewrite_interval_s, kShortestTickS, kTickS));
    std::unique_lock<std::mutex> lk(mu_);
    while (!workers_done.wait_for(lk, tick, [&] { return live_workers == 0; })) {
      if (!stop_ && interrupt_signal() != 0) {
        stop_with(std::make_exception_ptr(Interrupted(interrupt_signal())));
      }
      report();
      if (!unwritten_ || Clock::now() < next_write_) continue;
      lk.unlock();
      try {
        write_results(snapshot());
      } catch (...) {
        fail(std::current_exception());
      }
      lk.lock();
    }
    lk.unlock();
    pool.clear();  // joins
  }

  const SweepPlan& plan_;
  const SweepOptions& options_;
  const std::vector<TrialTask> tasks_;
  const Clock::time_point start_;                // of run_sweep: the progress line's clock
  std::vector<std::size_t> pending_;             // canonical indices left to run, in schedule order
  Clock::time_point next_write_ = Clock::now();  // the clock thread's (and run()'s) only
  mutable std::mutex mu_;
  TrialJournal journal_;
  SweepRun run_;
  SweepProgress progress_;
  std::size_t next_ = 0;       // into pending_
  std::size_t in_flight_ = 0;  // taken, neither finished nor dropped
  bool stop_ = false;
  std::exception_ptr error_;
  bool unwritten_ = false;      // results newer than the readable files
  SummaryCache summary_cache_;  // of the writer: run() before and after the pool, else the clock
};

// The workers for a sweep with `pending` trials left.
using WorkerFactory = std::function<std::vector<Worker>(std::size_t pending)>;

SweepRun run_queue(const SweepPlan& plan, const SweepOptions& options,
                   const WorkerFactory& make_workers) {
  plan.validate();
  if (options.threads < 1) {
    throw UsageError("--threads: must be >= 1, got " + std::to_string(options.threads));
  }
  const auto start = Clock::now();
  ensure_directory(options.out);
  const DirLock lock(options.out);
  remove_stale_temps(options.out,
                     {kSweepJson, kTrialsCsv, kSummaryCsv, kSummaryMd, kComparisonCsv, kFigurePng});
  SweepQueue queue(plan, options, open_sweep(plan, options.out, options.resume), start);
  return queue.run(make_workers(queue.pending()));
}

}  // namespace

SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options, const TrialFn& trial) {
  return run_queue(plan, options, [&](std::size_t pending) {
    // No more threads than trials left: the others would only start and stop.
    const std::size_t n = std::min(static_cast<std::size_t>(options.threads), pending);
    return std::vector<Worker>(n, trial_worker(trial));
  });
}

SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options,
                   const std::vector<Worker>& workers) {
  return run_queue(plan, options, [&](std::size_t) { return workers; });
}

std::string costs_text(const SweepRun& run, bool mpi) {
  constexpr double kMicro = 1e6;  // seconds to microseconds
  constexpr double kMilli = 1e3;  // seconds to milliseconds
  const double n = std::max(1, run.ran);
  const SweepCosts& c = run.costs;
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << "sweep stats: " << run.ran << " trials; recording "
     << c.record_s / n * kMicro << " us per trial (journal append, counts); " << c.rewrites
     << " rewrites of trials.csv and summaries, " << c.rewrite_s * kMilli << " ms in all";
  if (mpi) {
    os << "; rank 0 dispatcher awake " << c.dispatch_busy_s / n * kMicro << " us per trial, "
       << std::setprecision(3) << static_cast<double>(c.messages) / n << std::setprecision(1)
       << " messages per trial; " << c.remote_trials
       << " trials ran on other ranks; their threads waited " << c.handouts << " times for work, "
       << c.handout_wait_s * kMilli << " ms in all ("
       << (c.handouts > 0 ? c.handout_wait_s / static_cast<double>(c.handouts) * kMicro : 0.0)
       << " us each), against " << c.remote_run_s << " s of trial time";
  }
  return os.str();
}

}  // namespace cac::tasks
