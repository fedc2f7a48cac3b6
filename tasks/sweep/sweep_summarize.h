// `cac summarize`: the sweep's interval and comparison cells over stored trials.csv files that
// have no sweep.json beside them (docs/data keeps only trials.csv), pooled per (label, dt).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_report.h"

namespace cac::tasks {

// One input file: its rows and the label they take (empty: each row's algo; otherwise `label`
// if the file holds one algorithm, "label:algo" if it holds several).
struct TrialsInput {
  std::string file;  // as named, for messages
  std::string label;
  std::vector<StoredTrial> rows;
  std::string journal;  // the journal its rows marked from_journal come from, for messages
};

// The cells over `inputs` at the epoch cap `cap`, labels in order of first appearance and dts
// in order of first appearance within each label, the rows of one (label, dt) from every input
// pooled. A success after more than `cap` epochs counts as stuck there (so sweeps run with
// different --max-epochs compare at one budget). Refused (UsageError naming the file and the
// row): a stuck trial with fewer than `cap` epochs (`cap` is larger than the run's own, so a
// failure would not be beyond it), and a seed listed twice in one cell (a file given twice).
// Bootstraps are seeded as a sweep seeds them, bootstrap_seed(seed, algo, dt), with the algo of
// the cell's first row: so a folder's own trials.csv with its sweep's --seed and --max-epochs
// gives its summary.md's numbers. Throws UsageError for cap < 1.
std::vector<LabelledCell> summarize_trials(const std::vector<TrialsInput>& inputs, int cap,
                                           std::uint64_t seed);

}  // namespace cac::tasks
