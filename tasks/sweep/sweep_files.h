// The sweep's result files as text: trials.csv (one row per finished trial, read back on
// resume), summary.csv and summary.md (one row per cell), and the file names inside DIR.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tasks/sweep/sweep_plan.h"
#include "tasks/sweep/sweep_stats.h"

namespace cac::tasks {

// The file names inside DIR.
inline constexpr const char* kSweepJson = "sweep.json";
inline constexpr const char* kTrialsCsv = "trials.csv";
inline constexpr const char* kSummaryCsv = "summary.csv";
inline constexpr const char* kSummaryMd = "summary.md";
inline constexpr const char* kComparisonCsv = "comparison.csv";
inline constexpr const char* kFigurePng = "fig2.png";  // drawn by the app, not the engine

// trials.csv's header line (with its '\n'), and one row of it (with its '\n'): the journal's
// lines (sweep_journal.h) are these, byte for byte.
std::string trials_csv_header();
std::string format_trial_row(const TrialTask& task, const TrialRecord& record);

// trials.csv: header, then a row per finished trial in canonical order. Columns: the contract's
// algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s, then outcome
// (success|stuck|diverged).
std::string format_trials_csv(const SweepPlan& plan, const SweepResults& results);
// summary.csv: header, then a row per cell in canonical order (all cells, finished or not).
// Columns: the contract's, then diverged (count), then the 95% intervals over all trials
// (CellStats: Wilson rate, median and p90 epochs and seconds of experience with bootstrap
// intervals; a statistic beyond the cap is written ">CAP" for epochs, "inf" for seconds).
std::string format_summary_csv(const SweepPlan& plan, const SweepResults& results);
// The summary as Markdown (summary.md and the end-of-sweep stdout): the table over all trials
// with intervals, the comparison against `baseline` (empty: the first algorithm), and the
// epoch statistics over successful trials only.
std::string format_summary_markdown(const SweepPlan& plan, const SweepResults& results,
                                    const std::string& baseline = "");
// comparison.csv: per dt, each algorithm against `baseline` (empty: the first algorithm).
std::string format_comparison_csv(const SweepPlan& plan, const SweepResults& results,
                                  const std::string& baseline = "");

// summary.csv, summary.md and comparison.csv at once (the bootstraps computed once).
struct SummaryFiles {
  std::string csv;
  std::string markdown;
  std::string comparison;
};
class SummaryCache;
// `cache`, if given, keeps the cells' statistics between calls (SummaryCache).
SummaryFiles format_summary_files(const SweepPlan& plan, const SweepResults& results,
                                  const std::string& baseline = "", SummaryCache* cache = nullptr);

// A labelled (algorithm, dt) cell with its statistics (empty: no finished trial), the rows of
// the interval and comparison tables, shared by `cac sweep` and `cac compare`.
struct LabelledCell {
  std::string label;  // the algorithm, or "DIR:algo" across folders
  double dt = 0.0;
  std::optional<CellStats> stats;
};
// Cells of `plan` in canonical order, labelled `prefix` + algo, bootstraps seeded from the
// plan's seed, the algorithm and dt (bootstrap_seed), whatever the label.
std::vector<LabelledCell> labelled_cells(const SweepPlan& plan, const SweepResults& results,
                                         const std::string& prefix = "");
// The cells' statistics kept between rewrites of a running sweep's summary: a cell's bootstraps
// are recomputed only when its count of finished trials changed (results are only ever added,
// so the count identifies the cell's trials); one plan per cache.
class SummaryCache {
 public:
  const std::vector<LabelledCell>& cells(const SweepPlan& plan, const SweepResults& results);

 private:
  std::vector<int> counts_;
  std::vector<LabelledCell> cells_;
};

// The table over all trials with 95% intervals, `cap` = max_epochs.
std::string format_intervals_markdown(const std::vector<LabelledCell>& cells, int cap);
// Per dt, every other label against `baseline` (which must be one of the labels): the median
// ratio with its interval and Fisher's p. Markdown, with the convention stated once, or CSV.
std::string format_comparison_markdown(const std::vector<LabelledCell>& cells,
                                       const std::string& baseline, int cap);
std::string format_comparison_csv(const std::vector<LabelledCell>& cells,
                                  const std::string& baseline, int cap);

// Reads trials.csv text back into results for `plan`. Throws UsageError naming `file` and the
// line for a bad header, a malformed row, a trial outside the plan, a duplicate, or a seed
// that is not the one the plan derives (the file then belongs to another sweep).
SweepResults parse_trials_csv(const SweepPlan& plan, std::string_view text,
                              const std::string& file);
// One such row (without its '\n'; `legacy`: the 9-column form): its canonical index and record.
// Throws UsageError prefixed with `where` ("FILE line N: ").
std::pair<std::size_t, TrialRecord> parse_trials_row(const SweepPlan& plan, std::string_view line,
                                                     bool legacy, const std::string& where);

// A trials.csv row read without its plan (`cac summarize` of a stored file with no sweep.json
// beside it): the row's own algorithm, dt, trial index and seed, and its record.
struct StoredTrial {
  std::string algo;
  double dt = 0.0;
  int trial = 0;
  std::uint64_t seed = 0;
  TrialRecord record;
};
// Every row of trials.csv text (either header form), checked as parse_trials_row checks a row
// except against a plan: dt finite and > 0, trial >= 0, the record consistent. Throws
// UsageError naming `file` and the line.
std::vector<StoredTrial> parse_stored_trials(std::string_view text, const std::string& file);

}  // namespace cac::tasks
