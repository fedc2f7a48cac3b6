// The sweep's files: their names inside DIR, and trials.csv (one row per finished trial; the
// journal's rows are the same) as text, written and read back strictly. The summaries made
// from it are in sweep_report.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cac/tasks/sweep/sweep_plan.h"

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
// Reads trials.csv text back into results for `plan`. Throws UsageError naming `file` and the
// line for a bad header, a malformed row, an inconsistent record (record_inconsistency at the
// plan's max_epochs), a trial outside the plan, a duplicate, or a seed that is not the one the
// plan derives (the file then belongs to another sweep).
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
  int line = 0;               // in its file (the header is line 1)
  bool from_journal = false;  // read from the journal beside the file (sweep_journal.h)
};
// One such row (without its '\n'), checked as parse_trials_row checks a row except against a
// plan: dt finite and > 0, trial >= 0, the record consistent (record_inconsistency without a
// cap). Throws UsageError prefixed with `where` ("FILE line N: ").
StoredTrial parse_stored_row(std::string_view line, bool legacy, const std::string& where);
// Every row of trials.csv text (either header form), as parse_stored_row reads one. Throws
// UsageError naming `file` and the line.
std::vector<StoredTrial> parse_stored_trials(std::string_view text, const std::string& file);

}  // namespace cac::tasks
