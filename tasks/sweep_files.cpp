// trials.csv, summary.csv and summary.md written through CsvTable, and trials.csv read back
// strictly (every cell checked against the plan).
#include "tasks/sweep_files.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/csv.h"
#include "base/error.h"
#include "base/excerpt.h"
#include "base/number.h"
#include "tasks/sweep_seeds.h"
#include "tasks/sweep_stats.h"

namespace cac::tasks {

namespace {

// The contract's columns (docs/cli.md), then ours: added at the end, so readers by position
// of the contract's columns are unaffected.
constexpr const char* kTrialsHeader =
    "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome";
constexpr const char* kSummaryHeader =
    "algo,dt,trials,successes,success_rate,mean_epochs,median_epochs,p10_epochs,p90_epochs,"
    "diverged";
// trials.csv as the first version wrote it (no outcome: divergence then stopped the sweep, so
// every failure in it is stuck). Still read, so such a sweep can be resumed.
constexpr const char* kLegacyTrialsHeader =
    "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s";
constexpr std::size_t kLegacyColumns = 9;
constexpr std::size_t kColumns = 10;
// Milliseconds are plenty for a trial's wall time and keep the column short.
constexpr int kWallDecimals = 3;
// Summary statistics are for reading and plotting; six significant digits hide float noise
// (e.g. 0.30000000000000004) while keeping every epoch count up to 999999 exact.
constexpr int kStatDigits = 6;

std::vector<std::string> columns(std::string_view header) {
  std::vector<std::string> out;
  for (const std::string_view c : split(header, ',')) out.emplace_back(c);
  return out;
}

std::string format_stat(const std::optional<double>& v) {
  return v ? format_significant(*v, kStatDigits) : std::string();
}

std::string_view strip_cr(std::string_view s) {
  return (!s.empty() && s.back() == '\r') ? s.substr(0, s.size() - 1) : s;
}

// A trials.csv row's cells after algo, dt, trial and seed: the record, checked for consistency.
TrialRecord parse_record(const std::vector<std::string_view>& f, bool legacy,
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
  return o;
}

}  // namespace

namespace {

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

}  // namespace

std::string trials_csv_header() { return std::string(kTrialsHeader) + "\n"; }

std::string format_trial_row(const TrialTask& task, const TrialRecord& record) {
  CsvTable csv(columns(kTrialsHeader));
  add_trial_row(csv, task, record);
  return csv.text().substr(std::char_traits<char>::length(kTrialsHeader) + 1);
}

std::string format_trials_csv(const SweepPlan& plan, const SweepResults& results) {
  CsvTable csv(columns(kTrialsHeader));
  for (const auto& task : make_tasks(plan)) {
    const auto& r = results.at(task.index);
    if (r) add_trial_row(csv, task, *r);
  }
  return csv.text();
}

std::string format_summary_csv(const SweepPlan& plan, const SweepResults& results) {
  const auto cells = summarize_cells(plan, results);
  CsvTable csv(columns(kSummaryHeader));
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      const CellSummary& c = cells[plan.cell_index(a, d)];
      csv.add(plan.algos[a]).add(plan.dts[d]).add(c.trials).add(c.successes);
      for (const auto& stat :
           {c.success_rate, c.mean_epochs, c.median_epochs, c.p10_epochs, c.p90_epochs}) {
        csv.add(format_stat(stat));
      }
      csv.add(c.diverged);
      csv.end_row();
    }
  }
  return csv.text();
}

std::string format_summary_markdown(const SweepPlan& plan, const SweepResults& results) {
  const auto cells = summarize_cells(plan, results);
  const auto dash = [](const std::optional<double>& v) { return v ? format_stat(v) : "–"; };
  std::string out =
      "Epochs to success over successful trials (p10 / median / p90: linear interpolation).\n\n"
      "| algo | dt [s] | successes | median | p10 | p90 | mean | diverged |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      const CellSummary& c = cells[plan.cell_index(a, d)];
      out += "| " + plan.algos[a] + " | " + format_double(plan.dts[d]) + " | " +
             std::to_string(c.successes) + "/" + std::to_string(c.trials) + " | " +
             dash(c.median_epochs) + " | " + dash(c.p10_epochs) + " | " + dash(c.p90_epochs) +
             " | " + dash(c.mean_epochs) + " | " + std::to_string(c.diverged) + " |\n";
    }
  }
  return out;
}

std::pair<std::size_t, TrialRecord> parse_trials_row(const SweepPlan& plan, std::string_view line,
                                                     bool legacy, const std::string& where) {
  const std::size_t n_columns = legacy ? kLegacyColumns : kColumns;
  const auto f = split(strip_cr(line), ',');
  if (f.size() != n_columns) {
    throw UsageError(where + "expected " + std::to_string(n_columns) + " columns, got " +
                     std::to_string(f.size()));
  }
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
  return {idx, parse_record(f, legacy, where)};
}

SweepResults parse_trials_csv(const SweepPlan& plan, std::string_view text,
                              const std::string& file) {
  SweepResults results(plan.tasks());
  auto lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  const bool legacy = !lines.empty() && strip_cr(lines[0]) == kLegacyTrialsHeader;
  if (lines.empty() || (strip_cr(lines[0]) != kTrialsHeader && !legacy)) {
    throw UsageError(file + ": not a trials.csv (expected header " + kTrialsHeader + ")");
  }
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const std::string where = file + " line " + std::to_string(li + 1) + ": ";
    const auto [idx, o] = parse_trials_row(plan, lines[li], legacy, where);
    if (results[idx]) throw UsageError(where + "trial listed twice");
    results[idx] = o;
  }
  return results;
}

}  // namespace cac::tasks
