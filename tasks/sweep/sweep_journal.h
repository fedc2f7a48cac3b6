// The sweep's append-only record of finished trials, DIR/trials.journal.csv: trials.csv's header,
// then one trials.csv row per trial in the order they finished, each appended by one write(2)
// the moment its trial finishes. A crash of the process at any moment thus loses no finished
// trial, at a cost per trial that does not grow with the sweep; trials.csv and the summaries
// are rewritten from the results now and then, and --resume reads both files.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_plan.h"

namespace cac::tasks {

inline constexpr const char* kTrialsJournal = "trials.journal.csv";

// The journal's text merged into `results` (those of trials.csv). Every complete line must be a
// valid row of this sweep (else UsageError naming `file` and the line); a last line without its
// '\n' (an append cut by a crash of the machine) is ignored, as are the rows of trials already
// in `results` with the same record bar wall_s (rows rewritten into trials.csv before a crash).
// A row that contradicts trials.csv or an earlier row is refused. Returns the rows taken.
int merge_journal(const SweepPlan& plan, std::string_view text, const std::string& file,
                  SweepResults& results);

// The journal's rows as text: its complete lines after the header (a cut last line is no row).
// Throws UsageError naming `file` for another header.
std::vector<std::string_view> journal_rows(std::string_view text, const std::string& file);

// The journal's rows (read without a plan, as parse_stored_row reads them) added to `rows` (those
// of the trials.csv beside it), for `cac summarize` of a stopped sweep's trials.csv: the rows of
// trials already in `rows` with the same record bar wall_s are skipped, one that contradicts them
// is refused (UsageError naming `file` and the line). Returns the rows added.
int merge_stored_journal(std::string_view text, const std::string& file,
                         std::vector<StoredTrial>& rows);

// The open journal of a running sweep. Not thread-safe: the sweep appends under its lock.
class TrialJournal {
 public:
  // Opens `path` for appending, creating it with trials.csv's header if it is missing or empty,
  // and dropping a cut last line (see merge_journal). Throws RuntimeFailure naming the path.
  explicit TrialJournal(std::filesystem::path path);
  ~TrialJournal();
  TrialJournal(const TrialJournal&) = delete;
  TrialJournal& operator=(const TrialJournal&) = delete;

  // Appends one row (ending in '\n') with a single write. On an error (a full disk) the file is
  // cut back to its previous length, so it never holds half a row, and RuntimeFailure is thrown.
  void append(std::string_view row);
  // Closes and deletes the file: called once trials.csv holds every row it has.
  void remove();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  long long size_ = 0;  // bytes written so far: where a failed append is cut back to
};

}  // namespace cac::tasks
