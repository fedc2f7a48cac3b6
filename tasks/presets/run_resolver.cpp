// The run resolver: learner preset x task, then a config file and --set, then the checks.
#include "tasks/presets/run_resolver.h"

#include <algorithm>
#include <array>
#include <limits>

#include "base/error.h"
#include "base/excerpt.h"
#include "base/fileio.h"
#include "base/json_input.h"
#include "base/params.h"
#include "tasks/cartpole/trial_limits.h"

namespace cac::tasks {

namespace {

// Largest epoch budget a run accepts: at a millisecond an epoch, 11 days.
constexpr long long kMaxEpochsLimit = 1000000000LL;

std::string join(const std::vector<std::string>& names, std::string_view separator) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : std::string(separator)) + n;
  return s;
}

nlohmann::json read_config(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const UsageError& e) {
    throw UsageError(std::string("--config: ") + e.what());
  }
  nlohmann::json j;
  try {
    j = parse_json_input(text);
  } catch (const UsageError& e) {
    throw UsageError("--config " + path + ": malformed JSON: " + e.what());
  }
  if (!j.is_object()) throw UsageError("--config " + path + ": expected a JSON object");
  return j;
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

int checked_max_epochs(long long n, const std::string& where) {
  if (n < 1 || n > kMaxEpochsLimit) {
    throw UsageError(where + ": max epochs must be in [1, 1e9], got " + std::to_string(n));
  }
  return static_cast<int>(n);
}

bool has_prefix(std::string_view key, std::string_view prefix) {
  return key.substr(0, prefix.size()) == prefix;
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
    const std::vector<std::string> own = asked.task_names();
    run.task = asked.supports(kDefaultTask) ? std::string(kDefaultTask) : own.front();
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
  apply_keys(run.cfg, preset.set, where + ": set");
  apply_keys(run.cfg, def.set, def.file.string() + ": set");
  apply_keys(run.cfg, preset.tasks.at(run.tuned_for).value("set", nlohmann::json::object()),
             where + ": tasks." + run.tuned_for + ".set");
  return run;
}

TrainConfig preset(std::string_view algo) {
  return resolve_learner(PresetStore::shipped(), algo, std::nullopt, std::nullopt).cfg;
}

TrainConfig preset(std::string_view algo, std::string_view task) {
  return resolve_learner(PresetStore::shipped(), algo, std::string(task), std::nullopt).cfg;
}

std::vector<std::string> preset_names() { return PresetStore::shipped().learner_names(); }

std::optional<std::string> inert_reason(const TrainConfig& cfg, std::string_view key) {
  const core::AgentConfig& a = cfg.agent;
  const bool actor_critic = a.algo != core::Algo::Asace;
  const bool has_critic = a.algo == core::Algo::Cac && a.critic_kind != core::CriticKind::None;
  const bool continuous = a.actor_time_rule == core::ActorTimeRule::Continuous;
  if (key == "agent.critic.gamma") return "derived from agent.tau_c (gamma = exp(-dt/tau_c))";
  if (has_prefix(key, "agent.asace.") && a.algo != core::Algo::Asace) {
    return "used by agent.algo=asace only";
  }
  if (!actor_critic && (has_prefix(key, "agent.actor.") || has_prefix(key, "agent.actor_code.") ||
                        has_prefix(key, "agent.critic") || key == "agent.tau_c")) {
    return "agent.algo=asace has its own actor and critic (agent.asace.*)";
  }
  const bool critic_key = has_prefix(key, "agent.critic.") ||
                          has_prefix(key, "agent.critic_step") ||
                          key == "agent.critic_readout_step_ratio" || key == "agent.tau_c";
  if (critic_key && !has_critic) {
    return a.algo == core::Algo::Pg ? "agent.algo=pg has no critic"
                                    : "agent.critic_kind=none: there is no critic";
  }
  if ((key == "agent.critic.hidden_step" || key == "agent.critic.output_step") &&
      a.critic_step_rule == core::CriticStepRule::DtScaled) {
    return "set by agent.critic_step_rule=dt-scaled from agent.critic_step_coef (set "
           "agent.critic_step_rule=fixed to give the steps)";
  }
  if ((key == "agent.critic_step_coef" || key == "agent.critic_step_dt_ref" ||
       key == "agent.critic_readout_step_ratio") &&
      a.critic_step_rule == core::CriticStepRule::Fixed) {
    return "agent.critic_step_rule=fixed uses agent.critic.hidden_step and output_step";
  }
  if (has_prefix(key, "agent.critic_code.") && a.critic_kind != core::CriticKind::Coded) {
    return "used by agent.critic_kind=coded only";
  }
  if (a.critic_kind == core::CriticKind::Linear &&
      (key == "agent.critic.hidden_units" || key == "agent.critic.hidden_step" ||
       key == "agent.critic.hidden_init_range" || key == "agent.critic.readout_bias" ||
       key == "agent.critic.readout_init_first" || key == "agent.critic.activation" ||
       key == "agent.critic.tail_gain_max" || key == "agent.critic.bootstrap_unit_ratio")) {
    return "agent.critic_kind=linear has no hidden units";
  }
  if ((key == "agent.actor.trace_decay" || key == "agent.actor.noise_correlation" ||
       key == "agent.pg_baseline_rate") &&
      continuous) {
    return "agent.actor_time_rule=continuous derives it from agent.tau_a, agent.tau_n and "
           "agent.pg_baseline_rate_per_s";
  }
  if ((key == "agent.tau_a" || key == "agent.tau_n" || key == "agent.pg_baseline_rate_per_s") &&
      !continuous) {
    return "used by agent.actor_time_rule=continuous only (per-step: agent.actor.trace_decay, "
           "noise_correlation, pg_baseline_rate)";
  }
  if (has_prefix(key, "agent.pg_baseline_rate") && a.algo != core::Algo::Pg &&
      a.signal_mix.baseline_weight == 0.0) {
    return "used by agent.algo=pg and agent.signal_mix.baseline_weight > 0 only";
  }
  if (has_prefix(key, "agent.signal_mix.") && a.algo != core::Algo::Cac) {
    return "mixes the TD error of agent.algo=cac (with critic_kind=none the TD error is r)";
  }
  if ((key == "agent.signal_mix.slow_tau_c" || key == "agent.signal_mix.slow_lambda") &&
      a.signal_mix.slow_weight == 0.0) {
    return "used when agent.signal_mix.slow_weight > 0 only";
  }
  if ((key == "agent.actor_code.centres" || key == "agent.actor_code.range") &&
      a.actor_code.kind == core::ActorCodeKind::None) {
    return "agent.actor_code.kind=none: the actor reads the observation";
  }
  if ((key == "agent.actor_code.centres" || key == "agent.actor_code.range") &&
      a.actor_code.kind == core::ActorCodeKind::Prefix) {
    return "agent.actor_code.kind=prefix reads the observation's first agent.actor_code.inputs "
           "values (no grid)";
  }
  if (key == "agent.actor_code.inputs" && a.actor_code.kind != core::ActorCodeKind::Prefix) {
    return "used by agent.actor_code.kind=prefix only";
  }
  if (has_prefix(key, "task.rbf.") && cfg.task.observation != Observation::Rbf) {
    return "used by task.observation=rbf only";
  }
  if (key == "task.f_max" && cfg.task.actuation != sim::Actuation::Force) {
    return "used by task.actuation=force only";
  }
  if (key == "task.a_max" && cfg.task.actuation != sim::Actuation::Acceleration) {
    return "used by task.actuation=acceleration only";
  }
  return std::nullopt;
}

void check_effective_sets(const TrainConfig& cfg, const std::vector<std::string>& sets) {
  for (const auto& s : sets) {
    const std::string key = s.substr(0, s.find('='));
    if (const auto why = inert_reason(cfg, key)) {
      throw UsageError("--set " + key + ": has no effect here: " + *why);
    }
  }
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
  if (file && file->contains("algo")) {
    const std::string v = file_string(file->at("algo"), where, "algo");
    if (q.algo && v != *q.algo) {
      throw UsageError("--algo " + *q.algo + " conflicts with " + where + " (algo " + v +
                       "); drop one of them");
    }
    // A user's preset file is found again by its path (`preset`), a shipped one by its name.
    std::string preset;
    if (file->contains("preset")) preset = file_string(file->at("preset"), where, "preset");
    if (!q.algo) algo = is_preset_file(preset) ? preset : v;
  }
  std::optional<std::string> task = q.task;
  if (const auto* j = file_key(file, "task_preset", q.task.has_value())) {
    task = file_string(*j, where, "task_preset");
  }
  if (q.task && file && file->contains("task_preset") &&
      file_string(file->at("task_preset"), where, "task_preset") != *q.task) {
    throw UsageError("--task " + *q.task + " conflicts with " + where + " (task_preset " +
                     file->at("task_preset").get<std::string>() + "); drop one of them");
  }
  std::optional<std::string> tuned_for = q.tuned_for;
  if (const auto* j = file_key(file, "tuned_for", q.tuned_for.has_value())) {
    tuned_for = file_string(*j, where, "tuned_for");
  }
  if (!algo) algo = store.task(task.value_or(std::string(kDefaultTask))).default_algo;
  // A file of an earlier version (no `preset` key) may record paper2014 for a learner that ran
  // elsewhere (the bug of `--algo cac-swingup-gated`): its parameter tree is what ran, so the
  // learner's own task wins over the label.
  if (!q.task && task && file && !file->contains("preset")) {
    const LearnerPreset p = store.learner(*algo, "--algo");
    if (p.is_alias() ? p.alias_task != *task : !p.supports(*task)) task.reset();
  }
  r.learner = resolve_learner(store, *algo, task, tuned_for, "--algo");

  const TaskDef& def = store.task(r.learner.task);
  r.dt = q.dt.value_or(def.default_dt);
  if (const auto* j = file_key(file, "dt", q.dt.has_value())) {
    r.dt = json_to<double>(*j, where + ": key dt");
    check_dt(r.dt, where + ": key dt");
  } else {
    check_dt(r.dt, q.dt_name);
  }
  r.seed = q.seed.value_or(1);
  if (const auto* j = file_key(file, "seed", q.seed.has_value())) {
    r.seed = json_to<std::uint64_t>(*j, where + ": key seed");
  }
  r.max_epochs = checked_max_epochs(q.max_epochs.value_or(kDefaultMaxEpochs), q.max_epochs_name);
  if (const auto* j = file_key(file, "max_epochs", q.max_epochs.has_value())) {
    r.max_epochs =
        json_to<int>(*j, where + ": key max_epochs", 1, static_cast<int>(kMaxEpochsLimit));
  }
  if (file) {
    nlohmann::json params = *file;
    for (const auto k : kRunKeys) params.erase(std::string(k));
    try {
      params_from_json(r.learner.cfg, params);
    } catch (const UsageError& e) {
      throw UsageError(where + ": " + e.what());
    }
  }
  for (const auto& s : q.sets) apply_setting(r.learner.cfg, s);
  check_effective_sets(r.learner.cfg, q.sets);
  // Every refusal of the trial now, before anything is written.
  check_trial(r.learner.cfg, r.dt, q.dt_name);
  return r;
}

}  // namespace cac::tasks
