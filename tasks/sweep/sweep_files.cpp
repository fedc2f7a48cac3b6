// trials.csv written through CsvTable, and read back strictly: every cell parsed, every row
// checked for consistency (and against the plan where there is one), the file and line named.
#include "cac/tasks/sweep/sweep_files.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cac/base/csv.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/number.h"
#include "cac/tasks/sweep/sweep_seeds.h"

namespace cac::tasks {

namespace {

// The contract's columns (docs/cli.md), then ours: added at the end, so readers by position
// of the contract's columns are unaffected.
constexpr const char* kTrialsHeader =
    "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome";
// trials.csv as the first version wrote it (no outcome: divergence then stopped the sweep, so
// every failure in it is stuck). Still read, so such a sweep can be resumed.
constexpr const char* kLegacyTrialsHeader =
    "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s";
constexpr std::size_t kLegacyColumns = 9;
constexpr std::size_t kColumns = 10;
// Milliseconds are plenty for a trial's wall time and keep the column short.
constexpr int kWallDecimals = 3;

std::string_view strip_cr(std::string_view s) {
  return (!s.empty() && s.back() == '\r') ? s.substr(0, s.size() - 1) : s;
}

// A trials.csv row's cells after algo, dt, trial and seed: the record, each cell parsed, then
// the record checked as a whole (record_inconsistency) against `cap` (0: no plan known).
TrialRecord parse_record(const std::vector<std::string_view>& f, bool legacy, int cap,
                         const std::string& where) {
  TrialRecord o;
  if (f[4] != "0" && f[4] != "1") {
    throw UsageError(where + "success must be 0 or 1, got '" + excerpt(f[4]) + "'");
  }
  const bool success = f[4] == "1";
  if (success) {
    int ets = 0;
    if (!parse_number(f[5], ets) || ets < 0) {
      throw UsageError(where + "bad epochs_to_success '" + excerpt(f[5]) + "'");
    }
    o.epochs_to_success = ets;
  } else if (!f[5].empty()) {
    throw UsageError(where + "epochs_to_success must be empty for a failed trial");
  }
  if (!parse_number(f[6], o.epochs) || o.epochs < 0) {
    throw UsageError(where + "bad epochs '" + excerpt(f[6]) + "'");
  }
  if (!parse_number(f[7], o.steps) || o.steps < 0) {
    throw UsageError(where + "bad steps '" + excerpt(f[7]) + "'");
  }
  if (!parse_number(f[8], o.wall_s) || !(o.wall_s >= 0.0)) {
    throw UsageError(where + "bad wall_s '" + excerpt(f[8]) + "'");
  }
  const auto failure = [&](std::string_view text) {
    const auto named = enum_from_name<TrialOutcome>(text);
    return named == TrialOutcome::Diverged ? TrialOutcome::Diverged : TrialOutcome::Stuck;
  };
  const std::string_view outcome =
      legacy ? enum_name(success ? TrialOutcome::Success : TrialOutcome::Stuck) : f[9];
  o.outcome = success ? TrialOutcome::Success : failure(outcome);
  if (outcome != enum_name(o.outcome)) {
    throw UsageError(where + "outcome '" + excerpt(outcome) + "' does not fit success " +
                     excerpt(f[4]));
  }
  if (const auto why = record_inconsistency(o, cap)) throw UsageError(where + *why);
  return o;
}

void add_trial_row(CsvTable& csv, const TrialTask& task, const TrialRecord& r) {
  csv.add(task.algo).add(task.dt).add(task.trial).add(static_cast<unsigned long long>(task.seed));
  csv.add(r.success() ? "1" : "0");
  if (r.epochs_to_success) {
    csv.add(*r.epochs_to_success);
  } else {
    csv.add("");
  }
  csv.add(r.epochs).add(r.steps).add(format_fixed(r.wall_s, kWallDecimals));
  csv.add(enum_name(r.outcome));
  csv.end_row();
}

// The rows of trials.csv text (either header form), the header checked; `legacy` set for the
// first version's.
std::vector<std::string_view> trial_lines(std::string_view text, const std::string& file,
                                          bool& legacy) {
  auto lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  legacy = !lines.empty() && strip_cr(lines[0]) == kLegacyTrialsHeader;
  if (lines.empty() || (strip_cr(lines[0]) != kTrialsHeader && !legacy)) {
    throw UsageError(file + ": not a trials.csv (expected header " + kTrialsHeader + ")");
  }
  return lines;
}

// A row's cells, counted.
std::vector<std::string_view> row_cells(std::string_view line, bool legacy,
                                        const std::string& where) {
  const std::size_t n_columns = legacy ? kLegacyColumns : kColumns;
  auto f = split(strip_cr(line), ',');
  if (f.size() != n_columns) {
    throw UsageError(where + "expected " + std::to_string(n_columns) + " columns, got " +
                     std::to_string(f.size()));
  }
  return f;
}

std::string line_where(const std::string& file, std::size_t index) {
  return file + " line " + std::to_string(index + 1) + ": ";
}

}  // namespace

std::string trials_csv_header() { return std::string(kTrialsHeader) + "\n"; }

std::string format_trial_row(const TrialTask& task, const TrialRecord& record) {
  CsvTable csv = CsvTable::with_header(kTrialsHeader);
  add_trial_row(csv, task, record);
  return csv.text().substr(std::char_traits<char>::length(kTrialsHeader) + 1);
}

std::string format_trials_csv(const SweepPlan& plan, const SweepResults& results) {
  CsvTable csv = CsvTable::with_header(kTrialsHeader);
  for (const auto& task : make_tasks(plan)) {
    const auto& r = results.at(task.index);
    if (r) add_trial_row(csv, task, *r);
  }
  return csv.text();
}

std::pair<std::size_t, TrialRecord> parse_trials_row(const SweepPlan& plan, std::string_view line,
                                                     bool legacy, const std::string& where) {
  const auto f = row_cells(line, legacy, where);
  const auto algo_it = std::find(plan.algos.begin(), plan.algos.end(), f[0]);
  if (algo_it == plan.algos.end()) {
    throw UsageError(where + "algo '" + excerpt(f[0]) + "' is not in this sweep");
  }
  double dt = 0.0;
  if (!parse_number(f[1], dt)) throw UsageError(where + "bad dt '" + excerpt(f[1]) + "'");
  const auto dt_it = std::find(plan.dts.begin(), plan.dts.end(), dt);
  if (dt_it == plan.dts.end()) {
    throw UsageError(where + "dt " + excerpt(f[1]) + " is not in this sweep");
  }
  int trial = 0;
  if (!parse_number(f[2], trial) || trial < 0 || trial >= plan.trials) {
    throw UsageError(where + "trial '" + excerpt(f[2]) + "' is not in 0.." +
                     std::to_string(plan.trials - 1));
  }
  std::uint64_t seed = 0;
  const std::uint64_t want = trial_seed(plan.seed, *algo_it, dt, trial);
  if (!parse_number(f[3], seed) || seed != want) {
    throw UsageError(where + "seed '" + excerpt(f[3]) + "' is not this sweep's seed " +
                     std::to_string(want) + " for that trial");
  }
  const std::size_t idx =
      plan.task_index(static_cast<std::size_t>(algo_it - plan.algos.begin()),
                      static_cast<std::size_t>(dt_it - plan.dts.begin()), trial);
  return {idx, parse_record(f, legacy, plan.max_epochs, where)};
}

SweepResults parse_trials_csv(const SweepPlan& plan, std::string_view text,
                              const std::string& file) {
  SweepResults results(plan.tasks());
  bool legacy = false;
  const auto lines = trial_lines(text, file, legacy);
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const std::string where = line_where(file, li);
    const auto [idx, o] = parse_trials_row(plan, lines[li], legacy, where);
    if (results[idx]) throw UsageError(where + "trial listed twice");
    results[idx] = o;
  }
  return results;
}

StoredTrial parse_stored_row(std::string_view line, bool legacy, const std::string& where) {
  const auto f = row_cells(line, legacy, where);
  StoredTrial t;
  if (f[0].empty()) throw UsageError(where + "empty algo");
  t.algo = std::string(f[0]);
  if (!parse_number(f[1], t.dt) || !std::isfinite(t.dt) || !(t.dt > 0.0)) {
    throw UsageError(where + "bad dt '" + excerpt(f[1]) + "'");
  }
  if (!parse_number(f[2], t.trial) || t.trial < 0) {
    throw UsageError(where + "bad trial '" + excerpt(f[2]) + "'");
  }
  if (!parse_number(f[3], t.seed)) throw UsageError(where + "bad seed '" + excerpt(f[3]) + "'");
  t.record = parse_record(f, legacy, 0, where);
  return t;
}

std::vector<StoredTrial> parse_stored_trials(std::string_view text, const std::string& file) {
  bool legacy = false;
  const auto lines = trial_lines(text, file, legacy);
  std::vector<StoredTrial> rows;
  for (std::size_t li = 1; li < lines.size(); ++li) {
    rows.push_back(parse_stored_row(lines[li], legacy, line_where(file, li)));
    rows.back().line = static_cast<int>(li + 1);
  }
  return rows;
}

}  // namespace cac::tasks
