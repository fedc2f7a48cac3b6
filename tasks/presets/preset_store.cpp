// The store of preset files: names and tasks, the resolution of `extends` (a JSON merge patch)
// and `alias` with its bound and cycle check, and the dotted keys.
#include "cac/tasks/presets/preset_store.h"

#include <algorithm>
#include <array>
#include <memory>
#include <mutex>

#include "cac/base/data_dir.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/json_input.h"
#include "cac/base/params.h"
#include "cac/tasks/presets/preset_files.h"

namespace cac::tasks {

namespace {

namespace fs = std::filesystem;

// Presets one resolution follows at most, through `extends` and `alias` alike: a longer chain is
// a mistake (a cycle is refused as such before).
constexpr std::size_t kMaxPresetDepth = 16;

// The name a message gives a preset file: its file name inside the store, else its path.
std::string shown(const fs::path& file, const fs::path& store_dir) {
  return file.parent_path() == store_dir ? file.filename().string() : file.string();
}

// A preset file's identity, for finding a cycle: the same file reached by two spellings (or a
// link) is one file.
fs::path identity(const fs::path& file) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(file, ec);
  return ec ? fs::absolute(file).lexically_normal() : p;
}

bool tuned(const nlohmann::json& provenance) {
  const auto it = provenance.find("tuned");
  return it != provenance.end() && it->is_boolean() && it->get<bool>();
}

}  // namespace

bool is_preset_file(std::string_view name) {
  constexpr std::string_view kExt = ".json";
  return name.size() > kExt.size() && name.substr(name.size() - kExt.size()) == kExt;
}

void apply_keys(TrainConfig& cfg, const nlohmann::json& set, std::string_view where,
                const std::vector<std::string>* own) {
  // A dotted key holding an object is read as the nested object of a config file.
  std::vector<Setting> settings = settings_from_json_each(cfg, set, [&](const std::string& key) {
    const bool inherited = own && std::find(own->begin(), own->end(), key) == own->end();
    return inherited ? Trust::Lenient : Trust::Strict;
  });
  try {
    apply_settings(cfg, std::move(settings));
  } catch (const UsageError& e) {
    throw UsageError(std::string(where) + ": " + e.what());
  }
}

const std::vector<std::string>* own_section_keys(const LearnerPreset& p, std::string_view task) {
  const auto it = p.own_tasks.find(task);
  static const std::vector<std::string> kNone;
  return it == p.own_tasks.end() ? &kNone : &it->second;
}

// Tasks in the order of --help and messages: the default one first, then by name (a new task
// file needs no edit here).
std::vector<std::string> LearnerPreset::task_names() const {
  std::vector<std::string> names;
  if (supports(kDefaultTask)) names.emplace_back(kDefaultTask);
  for (auto it = tasks.begin(); it != tasks.end(); ++it) {
    if (it.key() != kDefaultTask) names.push_back(it.key());
  }
  return names;
}

std::vector<std::string> LearnerPreset::tuned_tasks() const {
  std::vector<std::string> names;
  for (const auto& t : task_names()) {
    const nlohmann::json& sec = tasks.at(t);
    const auto p = sec.find("provenance");
    const bool own =
        p != sec.end() ? tuned(*p) : tuned(provenance) && provenance.value("task", "") == t;
    if (own) names.push_back(t);
  }
  return names;
}

PresetStore::PresetStore(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError(dir.string() + ": no preset folder there");
  if (!fs::is_directory(dir / "tasks", ec)) {
    throw UsageError(dir.string() + ": no tasks/ folder there (the task definitions)");
  }
  for (const auto& file : json_files(dir / "tasks")) {
    TaskDef t = read_task_file(file);
    tasks_.emplace(t.name, std::move(t));
  }
  for (const auto& file : json_files(dir)) {
    nlohmann::json j = read_learner_file(file);
    const std::string where = file.string();
    const std::string name = string_key(j, "name", where, true);
    if (name != file.stem().string()) {
      throw UsageError(where + ": name '" + excerpt(name) + "' differs from the file's name");
    }
    files_.emplace(name, file);
    learners_.emplace(name, std::move(j));
  }
  // Every preset resolves, and every task names a default learner that runs on it.
  for (const auto& [name, j] : learners_) {
    Resolution chain;
    (void)resolve(name, "presets", chain, &resolved_);
  }
  for (const auto& [name, t] : tasks_) {
    const LearnerPreset p = learner(t.default_algo, t.file.string() + ": default_algo");
    if (!p.is_alias() && !p.supports(name)) {
      throw UsageError(t.file.string() + ": default_algo " + t.default_algo +
                       " does not run on task " + name);
    }
    // A best learner named by the task runs on it.
    for (const auto* b : {&t.best_cac, &t.best_any}) {
      if (!b->has_value()) continue;
      const std::string at =
          t.file.string() + ": best." + (b == &t.best_cac ? "cac" : "any") + ".preset";
      const LearnerPreset bp = learner((*b)->preset, at);
      if (!bp.is_alias() && !bp.supports(name)) {
        std::string what = at;
        what += ": " + (*b)->preset;
        what += " does not run on task " + name;
        throw UsageError(what);
      }
    }
  }
}

const PresetStore& PresetStore::shipped() {
  static std::once_flag once;
  static std::unique_ptr<PresetStore> store;
  std::call_once(once, [] { store = std::make_unique<PresetStore>(data_dir() / "presets"); });
  return *store;
}

const TaskDef& PresetStore::task(std::string_view name, std::string_view where) const {
  const auto it = tasks_.find(name);
  if (it == tasks_.end()) {
    throw UsageError(std::string(where) + ": unknown task '" + excerpt(name) + "' (" +
                     task_list(" | ") + ")");
  }
  return it->second;
}

std::vector<std::string> PresetStore::task_names() const {
  std::vector<std::string> names;
  if (tasks_.contains(kDefaultTask)) names.emplace_back(kDefaultTask);
  for (const auto& [name, t] : tasks_) {
    if (name != kDefaultTask) names.push_back(name);
  }
  return names;
}

std::string PresetStore::task_list(std::string_view separator) const {
  std::string list;
  for (const auto& t : task_names()) {
    if (!list.empty()) list += separator;
    list += t;
  }
  return list;
}

std::vector<std::string> PresetStore::learner_names() const {
  std::vector<std::string> names;
  names.reserve(learners_.size());
  for (const auto& [name, j] : learners_) names.push_back(name);
  return names;
}

const nlohmann::json& PresetStore::raw(std::string_view name, std::string_view flag) const {
  const auto it = learners_.find(name);
  if (it == learners_.end()) {
    throw UsageError(std::string(flag) + ": unknown preset '" + excerpt(name) +
                     "' (`cac presets` lists them; a preset file is a path ending in .json)");
  }
  return it->second;
}

LearnerPreset PresetStore::learner(std::string_view name_or_file, std::string_view flag) const {
  Resolution chain;
  return resolve(name_or_file, flag, chain, nullptr);
}

LearnerPreset PresetStore::resolve(std::string_view name_or_file, std::string_view flag,
                                   Resolution& chain, Memo* fill) const {
  nlohmann::json file_json;
  const nlohmann::json* raw_json = nullptr;
  fs::path file;
  const bool named = !is_preset_file(name_or_file);
  if (named) {
    raw_json = &raw(name_or_file, flag);  // first: it names an unknown preset
    if (const auto hit = resolved_.find(name_or_file); hit != resolved_.end()) {
      const std::vector<fs::path>& ids = hit->second.ids;
      const bool room = chain.steps.size() + ids.size() <= kMaxPresetDepth;
      const bool met = std::any_of(ids.begin(), ids.end(), [&](const fs::path& id) {
        return std::any_of(chain.steps.begin(), chain.steps.end(),
                           [&](const ResolutionStep& s) { return s.id == id; });
      });
      if (room && !met) {
        chain.visited.insert(chain.visited.end(), ids.begin(), ids.end());
        return hit->second.preset;
      }
    }
    file = files_.find(name_or_file)->second;
  } else {
    file = fs::path(name_or_file);
    try {
      file_json = read_json_object(file, "a preset");
    } catch (const UsageError& e) {
      throw UsageError(std::string(flag) + ": " + e.what());
    }
    check_learner(file_json, file.string());
    raw_json = &file_json;
  }
  // One count for `extends` and `alias` together, and a file met again is a cycle: each step
  // of either kind would otherwise recurse without end.
  const fs::path id = identity(file);
  const auto again = std::find_if(chain.steps.begin(), chain.steps.end(),
                                  [&](const ResolutionStep& s) { return s.id == id; });
  if (again != chain.steps.end() || chain.steps.size() >= kMaxPresetDepth) {
    std::string path;
    for (auto it = again == chain.steps.end() ? chain.steps.begin() : again;
         it != chain.steps.end(); ++it) {
      path += shown(it->file, dir_) + " -> ";
    }
    path += shown(file, dir_);
    throw UsageError(std::string(flag) + ": " +
                     (again != chain.steps.end()
                          ? "a cycle of presets (" + path + ")"
                          : "presets nest more than " + std::to_string(kMaxPresetDepth) +
                                " deep through extends and alias (" + path + ")"));
  }
  chain.steps.push_back({id, file});
  const std::size_t first = chain.visited.size();
  chain.visited.push_back(id);
  const bool files_before = chain.files;
  chain.files = !named;
  LearnerPreset p = build(*raw_json, file, chain, fill);
  chain.steps.pop_back();
  // Only a resolution through shipped names is kept: a preset file is read anew each time.
  if (fill != nullptr && !chain.files) {
    std::vector<fs::path> ids(chain.visited.begin() + static_cast<std::ptrdiff_t>(first),
                              chain.visited.end());
    fill->emplace(std::string(name_or_file), Resolved{p, std::move(ids)});
  }
  chain.files = chain.files || files_before;
  return p;
}

LearnerPreset PresetStore::build(const nlohmann::json& raw_json, const fs::path& file,
                                 Resolution& chain, Memo* fill) const {
  const std::string where = file.string();
  LearnerPreset p;
  p.file = file;
  p.name = string_key(raw_json, "name", where, false);
  if (p.name.empty()) p.name = file.stem().string();
  p.summary = string_key(raw_json, "summary", where, true);
  if (const auto a = raw_json.find("alias"); a != raw_json.end()) {
    p.alias_preset = a->at("preset").get<std::string>();
    // A preset file named by a relative path is found beside this file, wherever it is run.
    if (is_preset_file(p.alias_preset) && fs::path(p.alias_preset).is_relative()) {
      p.alias_preset = (file.parent_path() / p.alias_preset).string();
    }
    p.alias_task = a->at("task").get<std::string>();
    task(p.alias_task, where + ": alias.task");  // the pinned task exists
    const LearnerPreset target = resolve(p.alias_preset, where + ": alias.preset", chain, fill);
    if (target.is_alias()) throw UsageError(where + ": an alias must name a preset, not an alias");
    if (!target.supports(p.alias_task)) {
      throw UsageError(where + ": alias: " + p.alias_preset + " does not run on task " +
                       p.alias_task);
    }
    p.chain = {p.name};
    return p;
  }
  // The parent's resolved body, then this file as a JSON merge patch (RFC 7386) over it: keys
  // replace, objects merge, null removes (a task the parent runs on and this one does not).
  nlohmann::json body = {{"set", nlohmann::json::object()}, {"tasks", nlohmann::json::object()}};
  if (const std::string parent = string_key(raw_json, "extends", where, false); !parent.empty()) {
    const LearnerPreset base = resolve(parent, where + ": extends", chain, fill);
    if (base.is_alias()) throw UsageError(where + ": extends an alias (" + parent + ")");
    body["set"] = base.set;
    body["tasks"] = base.tasks;
    p.chain = base.chain;
    p.home_task = base.home_task;
  }
  nlohmann::json patch = nlohmann::json::object();
  patch["set"] = object_key(raw_json, "set", where);
  patch["tasks"] = object_key(raw_json, "tasks", where);
  body.merge_patch(patch);
  p.set = body["set"];
  p.tasks = body["tasks"];
  p.provenance = object_key(raw_json, "provenance", where);
  p.chain.insert(p.chain.begin(), p.name);
  for (auto it = patch["set"].begin(); it != patch["set"].end(); ++it)
    p.own_set.push_back(it.key());
  for (auto it = patch["tasks"].begin(); it != patch["tasks"].end(); ++it) {
    if (!it->is_object()) continue;
    std::vector<std::string>& own = p.own_tasks[it.key()];
    const nlohmann::json& sec = object_key(*it, "set", where);
    for (auto k = sec.begin(); k != sec.end(); ++k) own.push_back(k.key());
  }
  for (auto it = p.tasks.begin(); it != p.tasks.end(); ++it) {
    task(it.key(), where + ": tasks." + excerpt(it.key()));
  }
  if (p.tasks.empty()) throw UsageError(where + ": runs on no task (key tasks)");
  const std::vector<std::string> runs_on = p.task_names();
  const auto own = std::find_if(runs_on.begin(), runs_on.end(),
                                [&](const std::string& t) { return p.own_tasks.contains(t); });
  if (own != runs_on.end()) {
    p.home_task = *own;
  } else if (!p.supports(p.home_task)) {
    p.home_task = runs_on.front();
  }
  // The keys are checked now, on throwaway configurations resolved as a run on each task
  // would be, so that a bad file is refused whatever task a run picks.
  TrainConfig probe;
  apply_keys(probe, p.set, where + ": set", &p.own_set);
  for (auto it = p.tasks.begin(); it != p.tasks.end(); ++it) {
    TrainConfig on_task = probe;
    const TaskDef& def = task(it.key());
    apply_keys(on_task, def.set, def.file.string() + ": set");
    apply_keys(on_task, it->value("set", nlohmann::json::object()),
               where + ": tasks." + it.key() + ".set", own_section_keys(p, it.key()));
  }
  return p;
}

}  // namespace cac::tasks
