// Pools stored trials.csv rows into labelled cells and computes their statistics with the same
// code as a sweep's summary (cell_stats), re-censoring at the given cap.
#include "cac/tasks/sweep/sweep_summarize.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/number.h"

namespace cac::tasks {

namespace {

// A cell being pooled: its rows' records and seeds, and the algo that seeds its bootstrap.
struct Pool {
  std::string label;
  double dt = 0.0;
  std::string algo;
  std::vector<TrialRecord> records;
  std::set<std::uint64_t> seeds;
};

std::string row_label(const TrialsInput& in, const StoredTrial& row, bool one_algo) {
  if (in.label.empty()) return row.algo;
  return one_algo ? in.label : in.label + ":" + row.algo;
}

// The record at `cap`: a success beyond it is a failure within it.
TrialRecord censored(TrialRecord r, int cap) {
  if (r.success() && r.epochs_to_success && *r.epochs_to_success > cap) {
    r.outcome = TrialOutcome::Stuck;
    r.epochs_to_success.reset();
  }
  return r;
}

}  // namespace

std::vector<LabelledCell> summarize_trials(const std::vector<TrialsInput>& inputs, int cap,
                                           std::uint64_t seed) {
  if (cap < 1) throw UsageError("--max-epochs must be >= 1, got " + std::to_string(cap));
  std::vector<Pool> pools;
  for (const auto& in : inputs) {
    const bool one_algo = std::all_of(in.rows.begin(), in.rows.end(), [&](const StoredTrial& r) {
      return r.algo == in.rows.front().algo;
    });
    for (std::size_t i = 0; i < in.rows.size(); ++i) {
      const StoredTrial& row = in.rows[i];
      const std::string where =
          (row.from_journal ? in.journal : in.file) + " line " + std::to_string(row.line) + ": ";
      if (row.record.outcome == TrialOutcome::Stuck && row.record.epochs < cap) {
        throw UsageError(where + "a trial stuck after " + std::to_string(row.record.epochs) +
                         " epochs, fewer than --max-epochs " + std::to_string(cap) +
                         " (pass the cap the sweep ran with, or a smaller one)");
      }
      const std::string label = row_label(in, row, one_algo);
      auto it = std::find_if(pools.begin(), pools.end(),
                             [&](const Pool& p) { return p.label == label && p.dt == row.dt; });
      if (it == pools.end()) {
        // Keep a label's dts together, after its last cell so far.
        auto last = std::find_if(pools.rbegin(), pools.rend(),
                                 [&](const Pool& p) { return p.label == label; });
        const auto at = last == pools.rend() ? pools.end() : last.base();
        it = pools.insert(at, Pool{label, row.dt, row.algo, {}, {}});
      }
      if (!it->seeds.insert(row.seed).second) {
        std::string msg = where;
        msg += "trial seed " + std::to_string(row.seed) + " is already in " + label;
        msg += " at dt " + format_double(row.dt) + " (a file given twice?)";
        throw UsageError(msg);
      }
      it->records.push_back(censored(row.record, cap));
    }
  }
  std::vector<LabelledCell> cells;
  cells.reserve(pools.size());
  for (const auto& p : pools) {
    cells.push_back(
        {p.label, p.dt, cell_stats(p.records, p.dt, bootstrap_seed(seed, p.algo, p.dt))});
  }
  return cells;
}

}  // namespace cac::tasks
