// The run resolver: learner preset x task, then a config file and --set, then the checks.
#include "cac/tasks/presets/run_resolver.h"

#include <algorithm>
#include <array>
#include <limits>

#include "cac/base/enum_names.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/json_input.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/trial_limits.h"

namespace cac::tasks {

namespace {

std::string join(const std::vector<std::string>& names, std::string_view separator) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : std::string(separator)) + n;
  return s;
}

nlohmann::json read_config(const std::string& path) {
  try {
    return read_json_object(path, "a configuration");
  } catch (const UsageError& e) {
    throw UsageError(std::string("--config: ") + e.what());
  }
}

// The file's run key `key` if the flag was not given (flag > file > default).
const nlohmann::json* file_key(const std::optional<nlohmann::json>& file, const char* key,
                               bool flag_given) {
  if (flag_given || !file) return nullptr;
  const auto it = file->find(key);
  return it == file->end() ? nullptr : &*it;
}

std::string file_string(const nlohmann::json& j, const std::string& where, const char* key) {
  return json_to<std::string>(j, where + ": key " + key);
}

int checked_max_epochs(long long n, std::string_view where) {
  if (n < 1 || n > kMaxRunEpochs) {
    throw UsageError(std::string(where) + ": max epochs must be in [1, 1e9], got " +
                     std::to_string(n));
  }
  return static_cast<int>(n);
}

// The learner a preset chose, and who chose the preset ("--algo pg"): the run is labelled with
// it, so no later setting may train another one under its name.
struct ChosenLearner {
  std::string algo;
  std::string by;
};

// "agent.algo": the selector of the learner, as a key of the run's parameter tree.
std::string algo_key() {
  return std::string(kAgentKey) + "." + std::string(core::AgentConfig::kAlgoKey);
}

void refuse_other_learner(std::string_view algo, const ChosenLearner& chosen,
                          const std::string& setting) {
  if (algo == chosen.algo) return;
  throw UsageError(setting + " " + excerpt(algo) + " conflicts with " + chosen.by + " (a " +
                   chosen.algo +
                   " learner): the run would be labelled with the other; drop one "
                   "of them");
}

void check_learner_kept(const TrainConfig& cfg, const ChosenLearner& chosen,
                        const std::string& setting) {
  refuse_other_learner(cfg.agent.algo_name(), chosen, setting);
}

// A file's agent tree that names another learner is refused before its keys are read: they are
// that learner's, and would be refused one by one as keys of an unchosen alternative.
void check_file_learner(const nlohmann::json& params, const ChosenLearner& chosen,
                        const std::string& where) {
  const auto agent = params.find(kAgentKey);
  if (agent == params.end() || !agent->is_object()) return;
  const auto key = agent->find(core::AgentConfig::kAlgoKey);
  if (key == agent->end()) return;
  const std::string setting = where + ": key " + algo_key();
  refuse_other_learner(json_to<std::string>(*key, setting), chosen, setting);
}

}  // namespace

LearnerRun resolve_learner(const PresetStore& store, std::string_view algo,
                           const std::optional<std::string>& task,
                           const std::optional<std::string>& tuned_for, std::string_view flag) {
  LearnerRun run;
  const LearnerPreset asked = store.learner(algo, flag);
  run.algo = asked.name;
  LearnerPreset preset = asked;
  if (asked.is_alias()) {
    if (task && *task != asked.alias_task) {
      throw UsageError(std::string(flag) + " " + asked.name + " is " + asked.alias_preset +
                       " on task " + asked.alias_task + ": for task " + *task + " use " +
                       std::string(flag) + " " + asked.alias_preset + " --task " + *task);
    }
    preset = store.learner(asked.alias_preset, flag);
    run.task = asked.alias_task;
  } else if (task) {
    run.task = *task;
  } else {
    run.task = asked.supports(kDefaultTask) ? std::string(kDefaultTask) : asked.home_task;
  }
  const TaskDef& def = store.task(run.task);  // an unknown --task is named as such first
  run.preset = is_preset_file(algo) ? std::string(algo) : preset.name;
  if (!preset.supports(run.task)) {
    throw UsageError(std::string(flag) + ": preset " + asked.name + " runs on task" +
                     (preset.tasks.size() > 1 ? "s " : " ") + join(preset.task_names(), ", ") +
                     ", not on " + run.task + " (cac presets " + asked.name + ")");
  }
  run.tuned_for = tuned_for.value_or(run.task);
  if (!preset.supports(run.tuned_for)) {
    throw UsageError("--tuned-for: preset " + asked.name + " has no section for task " +
                     run.tuned_for + " (it has " + join(preset.task_names(), ", ") + ")");
  }
  const std::string where = preset.file.string();
  apply_keys(run.cfg, preset.set, where + ": set", &preset.own_set);
  apply_keys(run.cfg, def.set, def.file.string() + ": set");
  apply_keys(run.cfg, preset.tasks.at(run.tuned_for).value("set", nlohmann::json::object()),
             where + ": tasks." + run.tuned_for + ".set", own_section_keys(preset, run.tuned_for));
  return run;
}

TrainConfig preset(std::string_view algo) {
  return resolve_learner(PresetStore::shipped(), algo, std::nullopt, std::nullopt).cfg;
}

TrainConfig preset(std::string_view algo, std::string_view task) {
  return resolve_learner(PresetStore::shipped(), algo, std::string(task), std::nullopt).cfg;
}

std::vector<std::string> preset_names() { return PresetStore::shipped().learner_names(); }

void check_config_learner(const nlohmann::json& config, const std::string& where,
                          std::string_view agent_algo, const std::string& agent_where) {
  const auto agent = config.find(kAgentKey);
  if (agent == config.end() || !agent->is_object()) return;
  const auto key = agent->find(core::AgentConfig::kAlgoKey);
  if (key == agent->end()) return;
  const std::string algo = json_to<std::string>(*key, where + ": key " + algo_key());
  if (algo == agent_algo) return;
  throw UsageError(where + ": key " + algo_key() + " " + excerpt(algo) + " conflicts with " +
                   agent_where + " (a " + std::string(agent_algo) + " learner); drop one of them");
}

nlohmann::json ResolvedRun::config_json(std::string_view version) const {
  nlohmann::json j = params_to_json(learner.cfg);
  j["algo"] = learner.algo;
  j["preset"] = learner.preset;
  j["task_preset"] = learner.task;
  j["tuned_for"] = learner.tuned_for;
  j["dt"] = dt;
  j["seed"] = seed;
  j["max_epochs"] = max_epochs;
  j["version"] = std::string(version);
  return j;
}

ResolvedRun resolve_run(const RunRequest& q, const PresetStore& store) {
  std::optional<nlohmann::json> file;
  if (q.config_file) file = read_config(*q.config_file);
  const std::string where = "--config " + q.config_file.value_or("");
  ResolvedRun r;

  // The learner and its task are not plain settings: a file's may replace the defaults, never
  // a flag that asks for another (its parameters would override the flag's preset, silently
  // mislabelling the run). A file's `preset` (the name its keys came from) is what is resolved
  // again; its `algo` is the label. Files of earlier versions have only `algo`.
  std::optional<std::string> algo = q.algo;
  std::string algo_by = q.algo ? "--algo " + excerpt(*q.algo) : std::string();
  if (file && file->contains("algo")) {
    const std::string v = file_string(file->at("algo"), where, "algo");
    if (q.algo && v != *q.algo) {
      throw UsageError("--algo " + *q.algo + " conflicts with " + where + " (algo " + v +
                       "); drop one of them");
    }
    // A user's preset file is found again by its path (`preset`), a shipped one by its name.
    std::string preset;
    if (file->contains("preset")) preset = file_string(file->at("preset"), where, "preset");
    if (!q.algo) {
      algo = is_preset_file(preset) ? preset : v;
      algo_by = where + ": key algo " + excerpt(v);
    }
  }
  std::optional<std::string> task = q.task;
  std::string task_where = "--task";
  if (const auto* j = file_key(file, "task_preset", q.task.has_value())) {
    task = file_string(*j, where, "task_preset");
    task_where = where + ": key task_preset";
  }
  // An unknown task is named where it came from, before anything else is resolved on it.
  if (task) store.task(*task, task_where);
  if (q.task && file && file->contains("task_preset") &&
      file_string(file->at("task_preset"), where, "task_preset") != *q.task) {
    throw UsageError("--task " + *q.task + " conflicts with " + where + " (task_preset " +
                     file->at("task_preset").get<std::string>() + "); drop one of them");
  }
  std::optional<std::string> tuned_for = q.tuned_for;
  if (const auto* j = file_key(file, "tuned_for", q.tuned_for.has_value())) {
    tuned_for = file_string(*j, where, "tuned_for");
  }
  if (!algo) {
    const TaskDef& def = store.task(task.value_or(std::string(kDefaultTask)));
    algo = def.default_algo;
    algo_by = "the default learner " + *algo + " of task " + def.name;
  }
  // A file of an earlier version (no `preset` key) may record paper2014 for a learner that ran
  // elsewhere (the bug of `--algo cac-swingup-gated`): its parameter tree is what ran, so the
  // learner's own task wins over the label.
  if (!q.task && task && file && !file->contains("preset")) {
    const LearnerPreset p = store.learner(*algo, "--algo");
    if (p.is_alias() ? p.alias_task != *task : !p.supports(*task)) task.reset();
  }
  r.learner = resolve_learner(store, *algo, task, tuned_for, "--algo");
  const ChosenLearner chosen{std::string(r.learner.cfg.agent.algo_name()), algo_by};

  // dt is named where it came from: the flag, the file's key, or the task's default.
  const TaskDef& def = store.task(r.learner.task);
  r.dt = q.dt.value_or(def.default_dt);
  std::string dt_source = q.dt ? q.dt_name : def.file.string() + ": key default_dt";
  if (const auto* j = file_key(file, "dt", q.dt.has_value())) {
    dt_source = where + ": key dt";
    r.dt = json_to<double>(*j, dt_source);
  }
  check_dt(r.dt, dt_source);
  r.seed = q.seed.value_or(1);
  if (const auto* j = file_key(file, "seed", q.seed.has_value())) {
    r.seed = json_to<std::uint64_t>(*j, where + ": key seed");
  }
  r.max_epochs = checked_max_epochs(q.max_epochs.value_or(kDefaultMaxEpochs), q.max_epochs_name);
  if (const auto* j = file_key(file, "max_epochs", q.max_epochs.has_value())) {
    r.max_epochs = json_to<int>(*j, where + ": key max_epochs", 1, static_cast<int>(kMaxRunEpochs));
  }
  if (file) {
    nlohmann::json params = *file;
    for (const auto k : kRunKeys) params.erase(std::string(k));
    check_file_learner(params, chosen, where);
    try {
      params_from_json(r.learner.cfg, params);
    } catch (const UsageError& e) {
      throw UsageError(where + ": " + e.what());
    }
    check_learner_kept(r.learner.cfg, chosen, where + ": key " + algo_key());
  }
  // What the user gives for this run: a key of an alternative the run does not choose is
  // refused, naming the alternative that owns it.
  std::vector<Setting> sets;
  bool algo_set = false;
  for (const auto& s : q.sets) {
    sets.push_back(parse_assignment(s));
    algo_set = algo_set || sets.back().key == algo_key();
  }
  apply_settings(r.learner.cfg, std::move(sets));
  if (algo_set) check_learner_kept(r.learner.cfg, chosen, "--set " + algo_key());
  // Every refusal of the trial now, before anything is written.
  check_trial(r.learner.cfg, r.dt, dt_source);
  return r;
}

}  // namespace cac::tasks
