// DIR/trials.journal.csv: read back line by line against the plan, and appended to with one
// write(2) per finished trial (see sweep_journal.h).
#include "cac/tasks/sweep/sweep_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <tuple>
#include <utility>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/number.h"
#include "cac/tasks/sweep/sweep_files.h"

namespace cac::tasks {

namespace {

// Equal as results: wall_s, the one column that differs between runs of a trial, aside.
bool same_result(const TrialRecord& a, const TrialRecord& b) {
  return a.outcome == b.outcome && a.epochs_to_success == b.epochs_to_success &&
         a.epochs == b.epochs && a.steps == b.steps;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

std::vector<std::string_view> journal_rows(std::string_view text, const std::string& file) {
  // Only complete lines count: what follows the last '\n' is an append that never finished.
  const std::size_t complete = text.rfind('\n');
  if (complete == std::string_view::npos) return {};  // created, header not yet written
  auto lines = split(text.substr(0, complete), '\n');
  const std::string header = trials_csv_header();
  if (lines.empty() || std::string(lines[0]) + "\n" != header) {
    throw UsageError(file + ": not a trials journal (expected header " +
                     header.substr(0, header.size() - 1) + ")");
  }
  lines.erase(lines.begin());
  return lines;
}

int merge_journal(const SweepPlan& plan, std::string_view text, const std::string& file,
                  SweepResults& results) {
  const auto rows = journal_rows(text, file);
  int taken = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = file + " line " + std::to_string(i + 2) + ": ";
    const auto [idx, record] = parse_trials_row(plan, rows[i], false, where);
    if (results[idx]) {
      if (!same_result(*results[idx], record)) {
        throw UsageError(where + "trial " + excerpt(rows[i]) +
                         " contradicts the same trial in trials.csv or earlier in the journal");
      }
      continue;
    }
    results[idx] = record;
    ++taken;
  }
  return taken;
}

int merge_stored_journal(std::string_view text, const std::string& file,
                         std::vector<StoredTrial>& rows) {
  // A trial is named by its algo, dt, trial index and seed.
  using Key = std::tuple<std::string, double, int, std::uint64_t>;
  std::map<Key, TrialRecord> known;
  for (const auto& r : rows) known.emplace(Key{r.algo, r.dt, r.trial, r.seed}, r.record);
  const auto lines = journal_rows(text, file);
  int taken = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string where = file + " line " + std::to_string(i + 2) + ": ";
    StoredTrial t = parse_stored_row(lines[i], false, where);
    const auto [it, added] = known.emplace(Key{t.algo, t.dt, t.trial, t.seed}, t.record);
    if (!added) {
      if (!same_result(it->second, t.record)) {
        throw UsageError(where + "trial " + excerpt(lines[i]) +
                         " contradicts the same trial in trials.csv or earlier in the journal");
      }
      continue;
    }
    t.line = static_cast<int>(i + 2);
    t.from_journal = true;
    rows.push_back(std::move(t));
    ++taken;
  }
  return taken;
}

TrialJournal::TrialJournal(std::filesystem::path path) : path_(std::move(path)) {
  std::string existing;
  if (std::filesystem::exists(path_)) existing = read_file(path_);
  // A cut last line (a crash of the machine mid-append) is dropped before appending after it.
  const std::size_t keep = existing.rfind('\n') == std::string::npos ? 0 : existing.rfind('\n') + 1;
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);  // NOLINT
  if (fd_ < 0) throw RuntimeFailure("cannot open " + path_.string() + ": " + errno_text());
  if (keep != existing.size() && ::ftruncate(fd_, static_cast<off_t>(keep)) != 0) {
    const std::string why = errno_text();
    ::close(fd_);
    throw RuntimeFailure("cannot truncate " + path_.string() + ": " + why);
  }
  size_ = static_cast<long long>(keep);
  if (keep == 0) {
    try {
      append(trials_csv_header());
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
}

TrialJournal::~TrialJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialJournal::append(std::string_view row) {
  std::size_t written = 0;
  while (written < row.size()) {
    const ssize_t n = ::write(fd_, row.data() + written, row.size() - written);
    if (n < 0 && errno == EINTR) continue;  // a signal (SIGTERM is recorded, not fatal)
    if (n <= 0) {
      const std::string why = n < 0 ? errno_text() : std::string("nothing written");
      // Never half a row: a later append would run it into the next one.
      if (::ftruncate(fd_, static_cast<off_t>(size_)) != 0) {
        throw RuntimeFailure("write failed for " + path_.string() + " (" + why +
                             "), and cutting it back too: remove its last line");
      }
      throw RuntimeFailure("write failed for " + path_.string() + ": " + why);
    }
    written += static_cast<std::size_t>(n);
  }
  size_ += static_cast<long long>(row.size());
}

void TrialJournal::remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  if (ec) throw RuntimeFailure("cannot remove " + path_.string() + ": " + ec.message());
}

}  // namespace cac::tasks
