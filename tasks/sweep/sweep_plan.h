// What a Figure 2 sweep is: its plan (algorithms x time steps x trials, seed, epoch budget,
// configurations), its units of work in canonical order, the order they are handed out in, and
// what it keeps of a finished trial. No cart-pole here: the sweep runs any trial function.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/tasks/cartpole/trial_outcome.h"

namespace cac::tasks {

// Trials one sweep holds at most (algorithms x time steps x trials): each keeps a record in
// memory and a row of trials.csv, and at a second per trial this is over a day of CPU.
inline constexpr std::size_t kMaxSweepTrials = 100000;

// Everything that determines a sweep's results (the thread count does not). Written to
// DIR/sweep.json; a resume must request the same plan (or the same with more trials).
struct SweepPlan {
  std::vector<std::string> algos;        // in output order
  std::vector<double> dts;               // simulation time steps [s], in output order
  int trials = 20;                       // trials per (algo, dt) cell
  std::uint64_t seed = 1;                // root seed; trial seeds derive from it (trial_seed)
  int max_epochs = 40000;                // a trial without success by then is rejected as stuck
  std::string task = "paper2014";        // the task every algorithm runs on
  std::optional<std::string> tuned_for;  // the task whose preset sections apply, if not `task`
  std::vector<std::string> sets;         // --set KEY=VALUE, applied to every algo after its preset
  nlohmann::json configs = nlohmann::json::object();  // algo -> full effective configuration
  // algo -> {"preset", "task", "tuned_for"}: what each name resolved to (an alias's target).
  nlohmann::json presets = nlohmann::json::object();
  std::string version;  // of the program that ran the sweep

  // Throws UsageError naming the bad value: no algos, duplicate algos or dts, a dt that is
  // outside the range of check_dt, trials < 1, more than kMaxSweepTrials trials, max_epochs < 1.
  void validate() const;

  std::size_t cells() const { return algos.size() * dts.size(); }
  std::size_t tasks() const { return cells() * static_cast<std::size_t>(trials); }
  // Index of cell (algo, dt): algo * dts.size() + dt.
  std::size_t cell_index(std::size_t algo, std::size_t dt) const { return algo * dts.size() + dt; }
  // Canonical index of a trial: cell_index * trials + trial.
  std::size_t task_index(std::size_t algo, std::size_t dt, int trial) const {
    return cell_index(algo, dt) * static_cast<std::size_t>(trials) +
           static_cast<std::size_t>(trial);
  }
};

// The plan as sweep.json stores it.
nlohmann::json plan_to_json(const SweepPlan& plan);
// plan_to_json's value read back (how rank 0 of an MPI sweep tells the other ranks the plan),
// through the checked reader of input files (base/json_input.h). Throws UsageError naming
// `file` and the key for a missing key, a value of the wrong type or a count out of range
// (trials and max_epochs >= 1); validate() checks the rest.
SweepPlan plan_from_json(const nlohmann::json& j, const std::string& file = "sweep.json");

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

// Every trial of the plan in canonical order: algo (plan order), dt (plan order), trial.
std::vector<TrialTask> make_tasks(const SweepPlan& plan);

// Canonical indices in the order to hand them out: smallest dt first (most steps per simulated
// second, so the longest trials start early and the tail of the sweep is short), then trial
// index, then algo, so partial results cover every algorithm.
std::vector<std::size_t> schedule_order(const SweepPlan& plan);

// What the sweep keeps of one finished trial (a row of trials.csv). Diverged trials are
// reported by the trial function, not thrown (see cmd_sweep.cpp).
struct TrialRecord {
  TrialOutcome outcome = TrialOutcome::Stuck;
  std::optional<int> epochs_to_success;  // set iff outcome is success
  int epochs = 0;                        // epochs run
  long long steps = 0;                   // control steps run (run_trial's count)
  double wall_s = 0.0;                   // wall-clock time of the trial [s]
  bool success() const { return outcome == TrialOutcome::Success; }
  bool diverged() const { return outcome == TrialOutcome::Diverged; }
};

// Why `r` cannot be what a trial of at most `cap` epochs (0: not known) returned, or nullopt:
// every trial runs at least one epoch and every finished epoch at least one step (a diverged
// trial counts the epoch it diverged in, without its steps); a success comes at an epoch it
// ran; no trial runs past the cap. Checked for every record a sweep keeps and every row read.
std::optional<std::string> record_inconsistency(const TrialRecord& r, int cap);

// Results of a sweep: one optional record per canonical task index (empty = not run yet).
using SweepResults = std::vector<std::optional<TrialRecord>>;

// A one-line name of a trial, enough to rerun it alone with `cac train`:
// "trial ALGO dt=DT #TRIAL (seed SEED)".
std::string trial_name(const TrialTask& task);

}  // namespace cac::tasks
