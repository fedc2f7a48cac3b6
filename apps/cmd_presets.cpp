// `cac presets`: the learner presets and tasks that --algo and --task name, with where their
// numbers come from; `cac presets NAME` prints one preset's effective configuration.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cac/apps/commands.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/json_input.h"
#include "cac/base/params.h"
#include "cac/tasks/presets/preset_store.h"
#include "cac/tasks/presets/run_resolver.h"

namespace cac::app {

namespace {

constexpr std::size_t kNameWidth = 28;  // the longest shipped name (26) and two spaces

struct PresetsArgs {
  std::string name;
  std::string task;
  std::string tuned_for;
  bool json = false;
};

std::string join(const std::vector<std::string>& v, std::string_view sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : std::string(sep)) + x;
  return s;
}

std::string padded(const std::string& name) {
  return name + std::string(name.size() < kNameWidth ? kNameWidth - name.size() : 1, ' ');
}

// "paper2014*, long" with * on the tasks a tuning is recorded for.
std::string task_column(const tasks::LearnerPreset& p) {
  const std::vector<std::string> tuned = p.tuned_tasks();
  std::vector<std::string> out;
  for (const auto& t : p.task_names()) {
    out.push_back(t + (std::find(tuned.begin(), tuned.end(), t) != tuned.end() ? "*" : ""));
  }
  return join(out, ", ");
}

// Where the preset's tuning is recorded: its provenance's docs, else its note.
std::string docs_of(const nlohmann::json& provenance) {
  if (provenance.contains("docs")) return provenance.value("docs", "");
  return provenance.value("note", "");
}

// The per-environment presets of `python3 -m cac` (presets/gym/*.json, docs/gymnasium.md): the
// Python side reads and checks them whole; here only what the listing shows.
void list_gym_presets(const std::filesystem::path& dir, std::ostream& out) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".json") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  out << "\nGymnasium environments (python3 -m cac train --env ID; docs/gymnasium.md):\n\n";
  for (const auto& f : files) {
    const nlohmann::json j = read_json_object(f, "a Gymnasium preset");
    if (!j.contains("env") || !j["env"].is_string()) {
      throw UsageError(f.string() + ": expected an object with the string key 'env'");
    }
    // A key of the wrong type shows as empty: checking the file is the Python side's.
    const auto text = [](const nlohmann::json& o, const char* key) {
      return o.is_object() && o.contains(key) && o[key].is_string() ? o[key].get<std::string>()
                                                                    : std::string();
    };
    const nlohmann::json prov = j.value("provenance", nlohmann::json::object());
    const std::string docs = text(prov, "docs");
    out << "  " << padded(j["env"].get<std::string>()) << text(j, "summary") << "\n"
        << "  " << padded("") << "tuning: " << (docs.empty() ? text(prov, "note") : docs) << "\n";
  }
}

// The task's best learners as measured, one line each ("" if none is recorded).
std::string best_lines(const tasks::TaskDef& t, const std::string& indent) {
  std::string out;
  if (t.best_cac)
    out += indent + "best CAC: " + t.best_cac->preset + " (" + t.best_cac->evidence + ")\n";
  if (t.best_any) {
    out +=
        indent + "best learner found: " + t.best_any->preset + " (" + t.best_any->evidence + ")\n";
  }
  return out;
}

// `cac presets --task T`: the learners that run on T, the default and the best marked.
void list_task(const tasks::PresetStore& store, const std::string& name) {
  const tasks::TaskDef& t = store.task(name, "--task");
  std::ostringstream out;
  out << "Task " << name << ": " << t.summary << "\n  default dt " << t.default_dt << " s, learner "
      << t.default_algo << "\n"
      << best_lines(t, "  ") << "\nLearners that run on " << name
      << " (* tuned for it; <- default, [best CAC], [best found]):\n\n";
  for (const auto& n : store.learner_names()) {
    const tasks::LearnerPreset p = store.learner(n, "presets");
    if (p.is_alias() ? p.alias_task != name : !p.supports(name)) continue;
    const std::vector<std::string> tuned = p.tuned_tasks();
    const bool is_tuned = std::find(tuned.begin(), tuned.end(), name) != tuned.end();
    std::string marks;
    if (n == t.default_algo) marks += " <- default";
    if (t.best_cac && n == t.best_cac->preset) marks += " [best CAC]";
    if (t.best_any && n == t.best_any->preset) marks += " [best found]";
    out << "  " << padded(n + (is_tuned ? "*" : "")) << p.summary << marks << "\n";
  }
  std::cout << terminal_text(out.str());
}

// Both print through a buffer and terminal_text: summaries, notes and names come from preset
// files, which may hold control bytes (a NUL, an ESC sequence) a terminal must never get.
void list_presets(const tasks::PresetStore& store) {
  std::ostringstream out;
  out << "Learner presets (--algo NAME; a preset file NAME.json works too). Tasks marked *"
         " have a recorded tuning.\n\n";
  for (const auto& name : store.learner_names()) {
    const tasks::LearnerPreset p = store.learner(name, "presets");
    out << "  " << padded(name) << p.summary << "\n";
    if (p.is_alias()) {
      out << "  " << padded("") << "= --algo " << p.alias_preset << " --task " << p.alias_task
          << " (its trials keep this name's seeds)\n";
      continue;
    }
    out << "  " << padded("") << "tasks: " << task_column(p)
        << "; tuning: " << docs_of(p.provenance) << "\n";
  }
  out << "\nTasks (--task NAME):\n\n";
  for (const auto& name : store.task_names()) {
    const tasks::TaskDef& t = store.task(name);
    out << "  " << padded(name) << t.summary << "\n"
        << "  " << padded("") << "default dt " << t.default_dt << " s, learner " << t.default_algo
        << "\n"
        << best_lines(t, "  " + padded(""));
  }
  list_gym_presets(store.dir() / "gym", out);
  out << "\nFiles: " << store.dir().string()
      << ". `cac presets NAME` prints a preset's effective configuration; `cac presets --task T` "
         "the learners of task T with its best marked.\n";
  std::cout << terminal_text(out.str());
}

void show_preset(const PresetsArgs& a, const tasks::PresetStore& store) {
  const std::optional<std::string> task =
      a.task.empty() ? std::nullopt : std::optional<std::string>(a.task);
  const std::optional<std::string> tuned =
      a.tuned_for.empty() ? std::nullopt : std::optional<std::string>(a.tuned_for);
  const tasks::LearnerRun run = tasks::resolve_learner(store, a.name, task, tuned, "presets");
  tasks::ResolvedRun r;
  r.learner = run;
  r.dt = store.task(run.task).default_dt;
  std::ostringstream out;
  if (a.json) {
    nlohmann::json j = r.config_json(CAC_VERSION);
    j.erase("seed");
    j.erase("max_epochs");
    out << j.dump(2) << "\n";
    std::cout << terminal_text(out.str());
    return;
  }
  const tasks::LearnerPreset asked = store.learner(a.name, "presets");
  const tasks::LearnerPreset p = store.learner(run.preset, "presets");
  out << a.name << ": " << asked.summary << "\n";
  if (asked.is_alias()) {
    out << "  alias of --algo " << asked.alias_preset << " --task " << asked.alias_task << "\n";
  }
  out << "  file: " << p.file.string() << "\n  extends: " << join(p.chain, " <- ")
      << "\n  provenance: " << p.provenance.dump() << "\n  tasks:\n";
  for (const auto& t : p.task_names()) {
    const nlohmann::json& sec = p.tasks.at(t);
    out << "    " << t << ": " << sec.value("set", nlohmann::json::object()).size()
        << " keys tuned";
    if (sec.contains("provenance")) out << "; " << sec["provenance"].dump();
    out << "\n";
  }
  out << "\nEffective configuration on task " << run.task
      << (run.tuned_for != run.task ? " (tuned for " + run.tuned_for + ")" : "")
      << " (--json prints it as a config.json for --config):\n";
  tasks::TrainConfig cfg = run.cfg;
  const nlohmann::json values = params_to_json(cfg);
  for (const auto& [key, doc] : param_keys(cfg)) {
    std::string path = "/" + key;
    std::replace(path.begin(), path.end(), '.', '/');
    out << "  " << key << " = " << values.at(nlohmann::json::json_pointer(path)).dump() << "\n";
  }
  std::cout << terminal_text(out.str());
}

void setup_presets(CLI::App& app) {
  auto args = std::make_shared<PresetsArgs>();
  auto* sub = app.add_subcommand(
      "presets", "List the learner presets and tasks, or print one preset's configuration");
  sub->add_option("NAME", args->name, "a preset name or a preset file NAME.json");
  sub->add_option("--task", args->task,
                  "the task to show NAME on (default: its own); without NAME: the learners that "
                  "run on the task, its default and best marked");
  sub->add_option("--tuned-for", args->tuned_for,
                  "the task whose tuned values to apply (default: --task's own)");
  sub->add_flag("--json", args->json, "print NAME's configuration as a config.json");
  sub->footer("Preset files: presets/*.json (format: presets/README.md).");
  sub->callback([args]() {
    const tasks::PresetStore& store = tasks::PresetStore::shipped();
    if (args->name.empty() && !args->task.empty()) {
      if (!args->tuned_for.empty() || args->json) {
        throw UsageError("presets: --tuned-for and --json need a preset NAME");
      }
      list_task(store, args->task);
    } else if (args->name.empty()) {
      list_presets(store);
    } else {
      show_preset(*args, store);
    }
  });
}

}  // namespace

CAC_REGISTER_COMMAND("presets", 25, setup_presets)

}  // namespace cac::app
