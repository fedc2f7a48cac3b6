// The roll-out task of a saved policy (see policy_task.h).
#include "cac/tasks/presets/policy_task.h"

#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/json_input.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/presets/preset_store.h"
#include "cac/tasks/presets/run_resolver.h"

namespace cac::tasks {

namespace {

// The task preset: --task, else the config's "task_preset", else paper2014; a config that
// names another preset than --task is refused.
std::string policy_task_name(const PolicyTaskRequest& a, const nlohmann::json& j,
                             const std::string& file) {
  std::string name(kDefaultTask);
  const auto it = j.find("task_preset");
  if (it != j.end()) {
    if (!it->is_string()) throw UsageError("--config: " + file + ": task_preset is not a string");
    name = it->get<std::string>();
    if (!a.task.empty() && a.task != name) {
      throw UsageError("--task " + excerpt(a.task) + " conflicts with --config " + file +
                       " (task_preset " + name + "); drop one of them");
    }
  }
  if (!a.task.empty()) name = a.task;
  const bool from_file = a.task.empty() && it != j.end();  // an unknown one named at its source
  PresetStore::shipped().task(name,
                              from_file ? "--config " + file + ": key task_preset" : "--task");
  return name;
}

// The task preset (for the policy's algorithm) under the "task" tree and "dt" of --config,
// else of the config.json that `cac train` wrote next to the policy, else the preset's.
PolicyTask configured_task(const PolicyTaskRequest& a, std::string_view algo) {
  namespace fs = std::filesystem;
  fs::path cfg_file = a.config;
  if (cfg_file.empty()) {
    const fs::path beside = a.policy.parent_path() / "config.json";
    if (fs::exists(beside)) cfg_file = beside;
  }
  nlohmann::json j = nlohmann::json::object();
  if (!cfg_file.empty()) {
    try {
      j = read_json_object(cfg_file, "a configuration");
    } catch (const UsageError& e) {
      throw UsageError(std::string("--config: ") + e.what());
    }
    // What is rendered is the policy's learner: a configuration of another is refused.
    check_config_learner(j, "--config " + cfg_file.string(), algo, "--policy " + a.policy.string());
  }
  const std::string name = policy_task_name(a, j, cfg_file.string());
  PolicyTask out;
  out.name = name;
  // The algorithm's preset decides the observation (boxes for asace); saved agents name one.
  const PresetStore& store = PresetStore::shipped();
  out.task = resolve_learner(store, algo, name, std::nullopt, "--policy's algorithm").cfg.task;
  out.dt = store.task(name).default_dt;
  if (cfg_file.empty()) return out;
  if (!j.contains("task")) {
    throw UsageError("--config: " + cfg_file.string() + " has no \"task\" object");
  }
  try {
    // A config.json of 0.2.0 holds every task key, the unchosen actuation's too.
    const bool old = legacy_layout(TrainConfig{}, j);
    params_from_json(out.task, j["task"], old ? Trust::Lenient : Trust::Strict);
    out.task.validate();
  } catch (const UsageError& e) {
    throw UsageError("--config: " + cfg_file.string() + ": " + e.what());
  }
  const auto dt = j.find("dt");
  if (dt != j.end()) {
    out.dt = json_to<double>(*dt, "--config: " + cfg_file.string() + ": key dt");
    if (!(out.dt > 0.0)) {
      throw UsageError("--config: " + cfg_file.string() + ": dt must be a finite number > 0 [s]");
    }
    out.dt_given = true;
  }
  return out;
}

}  // namespace

PolicyTask resolve_policy_task(const PolicyTaskRequest& request, const SavedPolicy& agent) {
  PolicyTask pt = configured_task(request, agent.algo);
  const std::string policy_file = request.policy.string();
  if (!pt.dt_given) {
    // No config gives dt: roll out at the control period the policy was trained at (the save
    // format records it; load_agent has checked it is a number).
    pt.dt = nlohmann::json::parse(read_file(policy_file)).at("dt").get<double>();
  }
  // A tiny dt would roll out seconds / dt steps without a word.
  check_dt(pt.dt, pt.dt_given ? "--config dt" : "--policy " + policy_file + " dt");
  if (agent.observation_dim != pt.task.observation_dim()) {
    throw UsageError("--policy: " + policy_file + " observes " +
                     std::to_string(agent.observation_dim) + " values, the task gives " +
                     std::to_string(pt.task.observation_dim()) + " (give the training --config)");
  }
  return pt;
}

}  // namespace cac::tasks
