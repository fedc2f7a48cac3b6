// Reading and checking the preset files, `extends` as a JSON merge patch, and the dotted keys.
#include "tasks/presets/preset_store.h"

#include <algorithm>
#include <array>
#include <memory>
#include <mutex>
#include <set>

#include "base/data_dir.h"
#include "base/error.h"
#include "base/excerpt.h"
#include "base/fileio.h"
#include "base/json_input.h"
#include "base/params.h"

namespace cac::tasks {

namespace {

namespace fs = std::filesystem;

// `extends` chains longer than this are a cycle or a mistake.
constexpr int kMaxExtendsDepth = 16;

constexpr std::array<std::string_view, 7> kLearnerKeys{"name",  "summary", "extends",   "set",
                                                       "tasks", "alias",   "provenance"};
constexpr std::array<std::string_view, 8> kTaskKeys{
    "name", "summary", "default_dt", "default_dts", "default_algo", "set", "source", "provenance"};
constexpr std::array<std::string_view, 2> kSectionKeys{"set", "provenance"};

template <std::size_t N>
void check_keys(const nlohmann::json& j, const std::array<std::string_view, N>& known,
                const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
      std::string list;
      for (const auto k : known) {
        if (!list.empty()) list += ", ";
        list += k;
      }
      std::string msg = where + ": unknown key '";
      msg += excerpt(it.key());
      msg += "' (known: " + list + ")";
      throw UsageError(msg);
    }
  }
}

nlohmann::json read_json_file(const fs::path& file) {
  const std::string text = read_file(file);
  nlohmann::json j;
  try {
    j = parse_json_input(text);
  } catch (const UsageError& e) {
    throw UsageError(file.string() + ": malformed JSON: " + e.what());
  }
  if (!j.is_object()) throw UsageError(file.string() + ": expected a JSON object");
  return j;
}

std::string string_key(const nlohmann::json& j, const char* key, const std::string& where,
                       bool required) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (required) throw UsageError(where + ": missing key '" + key + "'");
    return {};
  }
  if (!it->is_string()) throw UsageError(where + ": key " + key + " must be a string");
  return it->get<std::string>();
}

const nlohmann::json& object_key(const nlohmann::json& j, const char* key,
                                 const std::string& where) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  const auto it = j.find(key);
  if (it == j.end()) return kEmpty;
  if (!it->is_object()) throw UsageError(where + ": key " + key + " must be an object");
  return *it;
}

// A finite number of the file: a JSON number, range-checked as a control period [s].
double positive_seconds(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number()) throw UsageError(where + ": must be a number [s], got " + excerpt(j.dump()));
  const double v = j.get<double>();
  if (!std::isfinite(v) || v <= 0.0) {
    throw UsageError(where + ": must be finite and > 0 [s], got " + excerpt(j.dump()));
  }
  return v;
}

TaskDef read_task(const fs::path& file) {
  const nlohmann::json j = read_json_file(file);
  const std::string where = file.string();
  check_keys(j, kTaskKeys, where);
  TaskDef t;
  t.file = file;
  t.name = string_key(j, "name", where, true);
  if (t.name != file.stem().string()) {
    throw UsageError(where + ": name '" + excerpt(t.name) + "' differs from the file's name");
  }
  t.summary = string_key(j, "summary", where, true);
  t.default_algo = string_key(j, "default_algo", where, true);
  t.source = string_key(j, "source", where, false);
  const auto dt = j.find("default_dt");
  if (dt == j.end()) throw UsageError(where + ": missing key 'default_dt'");
  t.default_dt = positive_seconds(*dt, where + ": key default_dt");
  const auto dts = j.find("default_dts");
  if (dts == j.end() || !dts->is_array() || dts->empty()) {
    throw UsageError(where + ": key default_dts must be a non-empty array of time steps [s]");
  }
  for (const auto& d : *dts) t.default_dts.push_back(positive_seconds(d, where + ": default_dts"));
  t.set = object_key(j, "set", where);
  for (auto it = t.set.begin(); it != t.set.end(); ++it) {
    if (it.key().rfind("task.", 0) != 0) {
      throw UsageError(where + ": key set." + excerpt(it.key()) +
                       ": a task sets task.* keys only (the learner's belong to its preset)");
    }
  }
  TrainConfig probe;
  apply_keys(probe, t.set, where);  // every key and value checked now, not at a run
  return t;
}

// A learner file's own checks (the keys of the file and of each task section).
void check_learner(const nlohmann::json& j, const std::string& where) {
  check_keys(j, kLearnerKeys, where);
  string_key(j, "summary", where, true);
  const bool alias = j.contains("alias");
  if (alias) {
    const nlohmann::json& a = object_key(j, "alias", where);
    string_key(a, "preset", where + ": alias", true);
    string_key(a, "task", where + ": alias", true);
    for (const char* k : {"extends", "set", "tasks"}) {
      if (j.contains(k)) throw UsageError(where + ": an alias has no key '" + k + "'");
    }
    return;
  }
  if (!j.contains("provenance")) {
    throw UsageError(where + ": missing key 'provenance' (where its numbers come from)");
  }
  object_key(j, "provenance", where);
  object_key(j, "set", where);
  const nlohmann::json& tasks = object_key(j, "tasks", where);
  for (auto it = tasks.begin(); it != tasks.end(); ++it) {
    if (it->is_null()) continue;  // the merge patch's removal of an inherited task
    const std::string sec = where + ": tasks." + excerpt(it.key());
    if (!it->is_object()) throw UsageError(sec + ": must be an object or null");
    check_keys(*it, kSectionKeys, sec);
    object_key(*it, "set", sec);
    object_key(*it, "provenance", sec);
  }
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
  std::vector<Setting> settings;
  for (auto it = set.begin(); it != set.end(); ++it) {
    const bool inherited = own && std::find(own->begin(), own->end(), it.key()) == own->end();
    // A dotted key holding an object is read as the nested object of a config file.
    const nlohmann::json one = {{it.key(), *it}};
    for (Setting& s : settings_from_json(cfg, one, inherited ? Trust::Lenient : Trust::Strict)) {
      settings.push_back(std::move(s));
    }
  }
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
  for (const auto& e : fs::directory_iterator(dir / "tasks")) {
    if (e.path().extension() != ".json") continue;
    TaskDef t = read_task(e.path());
    tasks_.emplace(t.name, std::move(t));
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    nlohmann::json j = read_json_file(e.path());
    const std::string where = e.path().string();
    check_learner(j, where);
    const std::string name = string_key(j, "name", where, true);
    if (name != e.path().stem().string()) {
      throw UsageError(where + ": name '" + excerpt(name) + "' differs from the file's name");
    }
    files_.emplace(name, e.path());
    learners_.emplace(name, std::move(j));
  }
  // Every preset resolves, and every task names a default learner that runs on it.
  for (const auto& [name, j] : learners_) (void)learner(name, "presets");
  for (const auto& [name, t] : tasks_) {
    const LearnerPreset p = learner(t.default_algo, t.file.string() + ": default_algo");
    if (!p.is_alias() && !p.supports(name)) {
      throw UsageError(t.file.string() + ": default_algo " + t.default_algo +
                       " does not run on task " + name);
    }
  }
}

const PresetStore& PresetStore::shipped() {
  static std::once_flag once;
  static std::unique_ptr<PresetStore> store;
  std::call_once(once, [] { store = std::make_unique<PresetStore>(data_dir() / "presets"); });
  return *store;
}

const TaskDef& PresetStore::task(std::string_view name) const {
  const auto it = tasks_.find(name);
  if (it == tasks_.end()) {
    throw UsageError("--task: unknown task '" + excerpt(name) + "' (" + task_list(" | ") + ")");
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
  if (is_preset_file(name_or_file)) {
    const fs::path file(name_or_file);
    nlohmann::json j;
    try {
      j = read_json_file(file);
    } catch (const UsageError& e) {
      throw UsageError(std::string(flag) + ": " + e.what());
    }
    check_learner(j, file.string());
    return build(j, file, flag, 0);
  }
  const nlohmann::json& j = raw(name_or_file, flag);  // first: it names an unknown preset
  return build(j, files_.find(name_or_file)->second, flag, 0);
}

LearnerPreset PresetStore::build(const nlohmann::json& raw_json, const fs::path& file,
                                 std::string_view flag, int depth) const {
  const std::string where = file.string();
  if (depth > kMaxExtendsDepth) {
    throw UsageError(where + ": extends more than " + std::to_string(kMaxExtendsDepth) +
                     " presets deep (a cycle?)");
  }
  LearnerPreset p;
  p.file = file;
  p.name = string_key(raw_json, "name", where, false);
  if (p.name.empty()) p.name = file.stem().string();
  p.summary = string_key(raw_json, "summary", where, true);
  if (const auto a = raw_json.find("alias"); a != raw_json.end()) {
    p.alias_preset = a->at("preset").get<std::string>();
    p.alias_task = a->at("task").get<std::string>();
    task(p.alias_task);  // the pinned task exists
    const LearnerPreset target = learner(p.alias_preset, where + ": alias.preset");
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
    const nlohmann::json& parent_json = raw(parent, where + ": extends");
    const LearnerPreset base = build(parent_json, files_.find(parent)->second, flag, depth + 1);
    if (base.is_alias()) throw UsageError(where + ": extends an alias (" + parent + ")");
    body["set"] = base.set;
    body["tasks"] = base.tasks;
    p.chain = base.chain;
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
  for (auto it = p.tasks.begin(); it != p.tasks.end(); ++it) task(it.key());
  if (p.tasks.empty()) throw UsageError(where + ": runs on no task (key tasks)");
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
