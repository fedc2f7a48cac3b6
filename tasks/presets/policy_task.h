// The task and control step a saved policy is rolled out on (`cac render --policy`): the task
// preset of --task, else of the training config.json (--config, or the one `cac train` wrote
// beside the policy), else paper2014; that config's "task" tree and "dt", else the policy's own
// training dt.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "cac/tasks/cartpole/cartpole_task.h"

namespace cac::tasks {

struct PolicyTaskRequest {
  std::filesystem::path policy;  // the policy.json the agent was loaded from
  std::string config;            // --config; empty: config.json beside the policy, if any
  std::string task;              // --task; empty: the config's task_preset, else paper2014
};

struct PolicyTask {
  std::string name;  // the task preset's name
  CartPoleTaskParams task;
  double dt = 0.0;        // [s], checked against the trial's range
  bool dt_given = false;  // from a config; else the policy's own training dt
};

// What resolve_policy_task needs of the loaded agent.
struct SavedPolicy {
  std::string algo;         // its learner ("cac", "asace", ...): its preset's code
  int observation_dim = 0;  // the inputs it observes
};

// The roll-out's task for the agent loaded from request.policy. Throws UsageError naming
// --config, --task or --policy and the file for a bad or conflicting config, an unknown task, a
// dt out of range, or a policy that does not observe what the task gives.
PolicyTask resolve_policy_task(const PolicyTaskRequest& request, const SavedPolicy& agent);

}  // namespace cac::tasks
