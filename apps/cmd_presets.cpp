// `cac presets`: the learner presets and tasks that --algo and --task name, with where their
// numbers come from; `cac presets NAME` prints one preset's effective configuration.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "base/excerpt.h"
#include "base/params.h"
#include "tasks/presets/preset_store.h"
#include "tasks/presets/run_resolver.h"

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
        << "\n";
  }
  out << "\nFiles: " << store.dir().string()
      << ". `cac presets NAME` prints a preset's effective configuration.\n";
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
  sub->add_option("--task", args->task, "the task to show NAME on (default: its own)");
  sub->add_option("--tuned-for", args->tuned_for,
                  "the task whose tuned values to apply (default: --task's own)");
  sub->add_flag("--json", args->json, "print NAME's configuration as a config.json");
  sub->footer("Preset files: presets/*.json (format: presets/README.md).");
  sub->callback([args]() {
    const tasks::PresetStore& store = tasks::PresetStore::shipped();
    if (args->name.empty()) {
      list_presets(store);
    } else {
      show_preset(*args, store);
    }
  });
}

}  // namespace

CAC_REGISTER_COMMAND("presets", 25, setup_presets)

}  // namespace cac::app
