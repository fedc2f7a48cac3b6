// The sweep's reports as text: summary.csv and summary.md (one row per cell), comparison.csv,
// and the interval and comparison tables that `cac compare` and `cac summarize` print too.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cac/tasks/sweep/sweep_plan.h"
#include "cac/tasks/sweep/sweep_stats.h"

namespace cac::tasks {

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

}  // namespace cac::tasks
