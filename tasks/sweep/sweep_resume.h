// Starting or resuming a sweep in its directory: refuse to overwrite a sweep without
// --resume, check that a resumed sweep is the one stored in DIR/sweep.json (the first JSON
// difference names what changed), and load its finished trials.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cac/tasks/sweep/sweep_plan.h"

namespace cac::tasks {

// Where two JSON values first differ: a dotted path ("max_epochs",
// "configs.cac.agent.actor.noise_std", "dts[2]") and the two values there (null when a side
// lacks the key). Objects are walked in key order, so the answer is deterministic.
struct JsonDifference {
  std::string path;
  nlohmann::json stored;
  nlohmann::json requested;
};
std::optional<JsonDifference> first_difference(const nlohmann::json& stored,
                                               const nlohmann::json& requested);

// Prepares `dir` (which must exist) for `plan` and returns the trials already finished there
// (in trials.csv and in the journal, sweep_journal.h). Without resume, a DIR that already
// holds a sweep (sweep.json, trials.csv or the journal) is refused with
// UsageError (say --resume); with resume, the stored sweep.json must equal plan_to_json(plan)
// (UsageError naming the first difference), except that plan.trials may be larger than the
// stored one (the sweep then grows: seeds do not depend on the trial count); --resume on a DIR
// without a sweep starts one. Writes DIR/sweep.json for a new or grown sweep.
SweepResults open_sweep(const SweepPlan& plan, const std::filesystem::path& dir, bool resume);

// A sweep folder read for reporting (`cac compare`): its sweep.json as stored, the plan in it,
// and the finished trials of trials.csv (none if the file is missing) and of the journal (the
// trials of a stopped or running sweep that trials.csv lacks, merged as --resume merges them).
// Throws UsageError naming the file: no sweep.json, invalid JSON, a missing or mistyped key, a
// plan that does not validate, or a trials.csv or journal that parse_trials_csv or
// merge_journal refuses.
struct StoredSweep {
  nlohmann::json json;
  SweepPlan plan;
  SweepResults results;
  int journal_rows = 0;  // of the results, those found only in the journal
};
StoredSweep read_sweep_dir(const std::filesystem::path& dir);

}  // namespace cac::tasks
