// The Figure 2 sweep engine: algorithms × time steps × trial indices run on a thread pool, with
// canonical, atomically rewritten CSV output and resume from its own files. It knows nothing of
// the cart-pole: the caller passes the trial as a function, so tests can run it on a fake.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace cac::tasks {

// Everything that determines a sweep's results (the thread count does not). Written to
// DIR/sweep.json; a resume must request the same plan (or the same with more trials).
struct SweepPlan {
  std::vector<std::string> algos;  // in output order
  std::vector<double> dts;         // simulation time steps [s], in output order
  int trials = 20;                 // trials per (algo, dt) cell
  std::uint64_t seed = 1;          // root seed; trial seeds derive from it (trial_seed)
  int max_epochs = 40000;          // a trial without success by then is rejected as stuck
  std::vector<std::string> sets;   // --set KEY=VALUE, applied to every algo after its preset
  nlohmann::json configs = nlohmann::json::object();  // algo -> full effective configuration
  std::string version;                                // of the program that ran the sweep

  // Throws UsageError naming the bad value: no algos, duplicate algos or dts, a dt that is
  // not a positive finite number, trials < 1, max_epochs < 1.
  void validate() const;
};

// The plan as sweep.json stores it.
nlohmann::json plan_to_json(const SweepPlan& plan);

// A trial's seed: a function of (seed, algo, dt, trial) only, never of the plan's other
// cells, the schedule or the thread count. dt enters through its exact binary value, so
// "0.010" and "0.01" name the same trial. The seed is below 2^63 (fits a signed 64-bit int).
std::uint64_t trial_seed(std::uint64_t seed, std::string_view algo, double dt, int trial);

// Shortest decimal text that reads back as exactly `v` (std::to_chars): how dt is printed.
std::string format_double(double v);

// One unit of work. `index` is the position in canonical order (algo, dt, trial).
struct TrialTask {
  std::size_t index = 0;
  std::size_t algo_index = 0;
  std::size_t dt_index = 0;
  int trial = 0;  // 0-based
  std::uint64_t seed = 0;
  std::string algo;
  double dt = 0.0;
};

// What the sweep keeps of one finished trial (a row of trials.csv). A trial ends in one of
// three ways: success; stuck (max_epochs without success); diverged (the learner blew up, a
// failure too — the trial function reports it instead of throwing, see cmd_sweep.cpp).
struct TrialOutcome {
  bool success = false;
  bool diverged = false;                 // implies !success
  std::optional<int> epochs_to_success;  // set iff success
  int epochs = 0;                        // epochs run
  long long steps = 0;                   // control steps run (run_trial's count)
  double wall_s = 0.0;                   // wall-clock time of the trial [s]
};

// Every trial of the plan in canonical order: algo (plan order), dt (plan order), trial.
std::vector<TrialTask> make_tasks(const SweepPlan& plan);

// Canonical indices in the order to hand them out: smallest dt first (most steps per simulated
// second, so the longest trials start early and the tail of the sweep is short), then trial
// index, then algo, so partial results cover every algorithm.
std::vector<std::size_t> schedule_order(const SweepPlan& plan);

// p-th quantile (p in [0, 1]) of `values` by linear interpolation between order statistics
// (Hyndman & Fan type 7, numpy's default): with x sorted ascending and h = (n - 1) p,
// q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). Median = quantile 0.5.
// Throws std::invalid_argument on an empty input or p outside [0, 1].
double quantile(std::vector<double> values, double p);

// Statistics of one (algo, dt) cell over its finished trials; epoch statistics are over the
// successful trials' epochs_to_success and empty when there are none.
struct CellSummary {
  int trials = 0;
  int successes = 0;
  int diverged = 0;                    // failed trials whose learner diverged
  std::optional<double> success_rate;  // empty when trials == 0
  std::optional<double> mean_epochs;
  std::optional<double> median_epochs;
  std::optional<double> p10_epochs;
  std::optional<double> p90_epochs;
};
CellSummary summarize(const std::vector<TrialOutcome>& outcomes);

// Results of a sweep: one optional outcome per canonical task index (empty = not run yet).
using SweepResults = std::vector<std::optional<TrialOutcome>>;

// Summaries of every cell, index algo_index * dts.size() + dt_index.
std::vector<CellSummary> summarize_cells(const SweepPlan& plan, const SweepResults& results);

// trials.csv: header, then a row per finished trial in canonical order. Columns: the contract's
// algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s, then outcome
// (success|stuck|diverged).
std::string format_trials_csv(const SweepPlan& plan, const SweepResults& results);
// summary.csv: header, then a row per cell in canonical order (all cells, finished or not).
// Columns: the contract's, then diverged (count).
std::string format_summary_csv(const SweepPlan& plan, const SweepResults& results);
// The summary as a Markdown table (summary.md and the end-of-sweep stdout).
std::string format_summary_markdown(const SweepPlan& plan, const SweepResults& results);

// Reads trials.csv text back into results for `plan`. Throws UsageError naming `file` and the
// line for a bad header, a malformed row, a trial outside the plan, a duplicate, or a seed
// that is not the one the plan derives (the file then belongs to another sweep).
SweepResults parse_trials_csv(const SweepPlan& plan, std::string_view text,
                              const std::string& file);

// Where two JSON values first differ: a dotted path ("max_epochs",
// "configs.cac.agent.actor.noise_std", "dts[2]") and the two values there (null when a side
// lacks the key). Objects are walked in key order, so the answer is deterministic.
struct JsonDifference {
  std::string path;
  nlohmann::json stored;
  nlohmann::json requested;
};
std::optional<JsonDifference> first_difference(const nlohmann::json& stored,
                                               const nlohmann::json& requested);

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
using TrialFn = std::function<TrialOutcome(const TrialTask&)>;

struct SweepOptions {
  std::filesystem::path out;  // DIR: sweep.json, trials.csv, summary.csv, summary.md
  bool resume = false;
  int threads = 1;  // worker threads (capped at the number of trials left)
  std::function<void(const SweepProgress&)> on_progress;  // called under the results lock
};

struct SweepRun {
  SweepResults results;  // complete for every task
  int resumed = 0;       // trials found finished in DIR/trials.csv
  int ran = 0;           // trials run by this call
  double wall_s = 0.0;   // wall-clock time of this call [s]
};

// The file names inside DIR.
inline constexpr const char* kSweepJson = "sweep.json";
inline constexpr const char* kTrialsCsv = "trials.csv";
inline constexpr const char* kSummaryCsv = "summary.csv";
inline constexpr const char* kSummaryMd = "summary.md";
inline constexpr const char* kFigurePng = "fig2.png";  // drawn by the app, not the engine

// Runs the plan into options.out. Without resume, a DIR that already holds a sweep
// (sweep.json or trials.csv) is refused with UsageError (say --resume); with resume, the
// stored sweep.json must equal plan_to_json(plan) (UsageError naming the first difference),
// except that plan.trials may be larger than the stored one (the sweep then grows: seeds do not
// depend on the trial count), and the trials in trials.csv are kept, not rerun; --resume on a
// DIR without a sweep starts one. A second sweep running on the same DIR is refused (advisory lock,
// released by the OS even on kill -9). trials.csv, summary.csv and summary.md are rewritten
// atomically as trials finish (at most every half second, and always before returning or
// rethrowing), so a kill -9 loses only the trials of the last half second. Throws UsageError /
// RuntimeFailure, or what `trial` throws (after the trials already running have finished and been
// written).
SweepRun run_sweep(const SweepPlan& plan, const SweepOptions& options, const TrialFn& trial);

}  // namespace cac::tasks
