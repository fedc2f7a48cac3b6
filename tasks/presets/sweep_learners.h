// The learners of a sweep: each algorithm of --algos resolved on the sweep's one task, with the
// sweep's --set given to every one of them, and the task a sweep without --task runs on.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cac/tasks/presets/preset_store.h"
#include "cac/tasks/presets/run_resolver.h"

namespace cac::tasks {

// Each algorithm's preset on `task` (resolve_learner, named as --algos), then every --set in
// order, validated. Throws UsageError for a --set of agent.algo (one --set for all would turn
// them into one learner under several labels) and for a --set that no algorithm of the sweep
// uses (naming why, from the first one).
std::vector<LearnerRun> sweep_learners(const PresetStore& store,
                                       const std::vector<std::string>& algos,
                                       const std::string& task,
                                       const std::optional<std::string>& tuned_for,
                                       const std::vector<std::string>& sets);

// The task of a sweep without --task: the one its algorithms run on by default (an alias's
// pinned task, else paper2014). Throws UsageError if they disagree: one sweep is one task.
std::string sweep_task(const PresetStore& store, const std::vector<std::string>& algos);

}  // namespace cac::tasks
