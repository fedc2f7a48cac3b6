// The sweep's result files as text: trials.csv (one row per finished trial, read back on
// resume), summary.csv and summary.md (one row per cell), and the file names inside DIR.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "tasks/sweep_plan.h"

namespace cac::tasks {

// The file names inside DIR.
inline constexpr const char* kSweepJson = "sweep.json";
inline constexpr const char* kTrialsCsv = "trials.csv";
inline constexpr const char* kSummaryCsv = "summary.csv";
inline constexpr const char* kSummaryMd = "summary.md";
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
// Columns: the contract's, then diverged (count).
std::string format_summary_csv(const SweepPlan& plan, const SweepResults& results);
// The summary as a Markdown table (summary.md and the end-of-sweep stdout).
std::string format_summary_markdown(const SweepPlan& plan, const SweepResults& results);

// Reads trials.csv text back into results for `plan`. Throws UsageError naming `file` and the
// line for a bad header, a malformed row, a trial outside the plan, a duplicate, or a seed
// that is not the one the plan derives (the file then belongs to another sweep).
SweepResults parse_trials_csv(const SweepPlan& plan, std::string_view text,
                              const std::string& file);
// One such row (without its '\n'; `legacy`: the 9-column form): its canonical index and record.
// Throws UsageError prefixed with `where` ("FILE line N: ").
std::pair<std::size_t, TrialRecord> parse_trials_row(const SweepPlan& plan, std::string_view line,
                                                     bool legacy, const std::string& where);

}  // namespace cac::tasks
