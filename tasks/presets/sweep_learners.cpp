// The learners and the default task of a sweep (see sweep_learners.h).
#include "tasks/presets/sweep_learners.h"

#include "base/error.h"
#include "base/params.h"

namespace cac::tasks {

std::vector<LearnerRun> sweep_learners(const PresetStore& store,
                                       const std::vector<std::string>& algos,
                                       const std::string& task,
                                       const std::optional<std::string>& tuned_for,
                                       const std::vector<std::string>& sets) {
  std::vector<LearnerRun> learners;
  for (const auto& algo : algos) {
    LearnerRun l = resolve_learner(store, algo, task, tuned_for, "--algos");
    const core::Algo learner = l.cfg.agent.algo;
    for (const auto& s : sets) apply_setting(l.cfg, s);
    // One --set for every algorithm must not turn them all into the same learner: rows
    // labelled "cac" would then come from another algorithm.
    if (l.cfg.agent.algo != learner) {
      throw UsageError("--set: agent.algo cannot be changed in a sweep (it comes from --algos)");
    }
    l.cfg.validate();
    learners.push_back(std::move(l));
  }
  // A --set that no algorithm of the sweep uses is a mistake (one that some use is not: it is
  // given to all of them).
  for (const auto& s : sets) {
    const std::string key = s.substr(0, s.find('='));
    std::optional<std::string> why;
    bool used = false;
    for (const auto& l : learners) {
      const auto r = inert_reason(l.cfg, key);
      if (!r) used = true;
      if (!why) why = r;
    }
    if (!used) throw UsageError("--set " + key + ": has no effect on any algorithm here: " + *why);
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
