// The learners and the default task of a sweep (see sweep_learners.h).
#include "cac/tasks/presets/sweep_learners.h"

#include "cac/base/error.h"
#include "cac/base/params.h"

namespace cac::tasks {

std::vector<LearnerRun> sweep_learners(const PresetStore& store,
                                       const std::vector<std::string>& algos,
                                       const std::string& task,
                                       const std::optional<std::string>& tuned_for,
                                       const std::vector<std::string>& sets) {
  std::vector<LearnerRun> learners;
  for (const auto& algo : algos) {
    LearnerRun l = resolve_learner(store, algo, task, tuned_for, "--algos");
    const std::string learner(l.cfg.agent.algo_name());
    // Each --set goes to every algorithm that has the key; the others drop it (below: one
    // that no algorithm has is refused).
    std::vector<Setting> settings;
    settings.reserve(sets.size());
    for (const auto& s : sets) settings.push_back(parse_assignment(s, Trust::Lenient));
    apply_settings(l.cfg, std::move(settings));
    // One --set for every algorithm must not turn them all into the same learner: rows
    // labelled "cac" would then come from another algorithm.
    if (l.cfg.agent.algo_name() != learner) {
      throw UsageError("--set: " + std::string(kAgentKey) + "." +
                       std::string(core::AgentConfig::kAlgoKey) +
                       " cannot be changed in a sweep (it comes from --algos)");
    }
    l.cfg.validate();
    learners.push_back(std::move(l));
  }
  // A --set that no algorithm of the sweep uses is a mistake (one that some use is not: it is
  // given to all of them).
  for (const auto& s : sets) {
    const std::string key = parse_assignment(s).key;
    bool used = false;
    for (const auto& l : learners) used = used || has_key(l.cfg, key);
    if (!used) {
      throw UsageError("--set " + key + ": has no effect on any algorithm here: " +
                       missing_key_reason(learners.front().cfg, key));
    }
  }
  return learners;
}

std::string sweep_task(const PresetStore& store, const std::vector<std::string>& algos) {
  std::string task;
  std::string first;
  for (const auto& algo : algos) {
    const std::string t = resolve_learner(store, algo, std::nullopt, std::nullopt, "--algos").task;
    if (task.empty()) {
      task = t;
      first = algo;
    } else if (t != task) {
      std::string msg = "--algos: " + first;
      msg += " runs on task " + task;
      msg += ", " + algo;
      msg += " on " + t;
      msg += ": one sweep is one task (give --task, or sweep them apart)";
      throw UsageError(msg);
    }
  }
  return task;
}

}  // namespace cac::tasks
