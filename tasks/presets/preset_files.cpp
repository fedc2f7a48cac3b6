// One preset or task file read and checked on its own: its keys, their types and values (see
// preset_files.h); the store resolves them together.
#include "cac/tasks/presets/preset_files.h"

#include <algorithm>
#include <array>
#include <string>
#include <system_error>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/json_input.h"
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/presets/preset_store.h"

namespace cac::tasks {

namespace fs = std::filesystem;

namespace {

constexpr std::array<std::string_view, 7> kLearnerKeys{"name",  "summary", "extends",   "set",
                                                       "tasks", "alias",   "provenance"};
constexpr std::array<std::string_view, 9> kTaskKeys{"name",        "summary",      "default_dt",
                                                    "default_dts", "default_algo", "set",
                                                    "source",      "provenance",   "best"};
constexpr std::array<std::string_view, 2> kBestKeys{"cac", "any"};
constexpr std::array<std::string_view, 2> kBestEntryKeys{"preset", "evidence"};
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

}  // namespace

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

namespace {

// A control period of the file [s]: a JSON number in the range every trial accepts, so that a
// run taking it as its default is refused here, naming the file and key, not a flag not given.
double control_period(const nlohmann::json& j, const std::string& where) {
  const double v = json_to<double>(j, where);
  check_dt(v, where);
  return v;
}

}  // namespace

TaskDef read_task_file(const fs::path& file) {
  const nlohmann::json j = read_json_object(file, "a task");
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
  t.default_dt = control_period(*dt, where + ": key default_dt");
  const auto dts = j.find("default_dts");
  if (dts == j.end() || !dts->is_array() || dts->empty()) {
    throw UsageError(where + ": key default_dts must be a non-empty array of time steps [s]");
  }
  for (std::size_t i = 0; i < dts->size(); ++i) {
    t.default_dts.push_back(
        control_period((*dts)[i], where + ": key default_dts[" + std::to_string(i) + "]"));
  }
  t.set = object_key(j, "set", where);
  for (auto it = t.set.begin(); it != t.set.end(); ++it) {
    if (it.key().rfind("task.", 0) != 0) {
      throw UsageError(where + ": key set." + excerpt(it.key()) +
                       ": a task sets task.* keys only (the learner's belong to its preset)");
    }
  }
  TrainConfig probe;
  apply_keys(probe, t.set, where);  // every key and value checked now, not at a run
  if (j.contains("best")) {
    const nlohmann::json& best = object_key(j, "best", where);
    check_keys(best, kBestKeys, where + ": best");
    for (const char* which : {"cac", "any"}) {
      if (!best.contains(which)) continue;
      const std::string at = where + ": best." + which;
      const nlohmann::json& e = object_key(best, which, where + ": best");
      check_keys(e, kBestEntryKeys, at);
      TaskDef::Best b{string_key(e, "preset", at, true), string_key(e, "evidence", at, true)};
      (std::string_view(which) == "cac" ? t.best_cac : t.best_any) = std::move(b);
    }
  }
  return t;
}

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

nlohmann::json read_learner_file(const fs::path& file) {
  nlohmann::json j = read_json_object(file, "a preset");
  check_learner(j, file.string());
  return j;
}

std::vector<fs::path> json_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".json" && it->is_regular_file(ec)) files.push_back(it->path());
  }
  if (ec) throw UsageError(dir.string() + ": cannot list the folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace cac::tasks
