// The resume check of a sweep directory: existing files, the stored plan against the requested
// one, and the finished trials read back from trials.csv and the journal.
#include "cac/tasks/sweep/sweep_resume.h"

#include <limits>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/base/json_input.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_journal.h"

namespace cac::tasks {

namespace {

// What a sweep.json holds, for the refusal of one that is not an object.
constexpr const char* kSweepJsonIs = "a sweep configuration";

std::string dump_short(const nlohmann::json& j) {
  constexpr std::size_t kMaxShown = 60;  // keep the one-line error readable
  std::string s = j.is_null() ? std::string("(missing)") : j.dump();
  if (s.size() > kMaxShown) s = s.substr(0, kMaxShown) + "...";
  return s;
}

std::optional<JsonDifference> diff_at(const nlohmann::json& a, const nlohmann::json& b,
                                      const std::string& path) {
  const auto child = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (a.is_object() && b.is_object()) {
    // nlohmann::json objects iterate in key order: the first difference is well defined.
    for (auto it = a.begin(); it != a.end(); ++it) {
      const auto other = b.find(it.key());
      if (other == b.end()) return JsonDifference{child(it.key()), it.value(), nullptr};
      if (auto d = diff_at(it.value(), *other, child(it.key()))) return d;
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key())) return JsonDifference{child(it.key()), nullptr, it.value()};
    }
    return std::nullopt;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (auto d = diff_at(a[i], b[i], path + "[" + std::to_string(i) + "]")) return d;
    }
    return std::nullopt;
  }
  if (a == b) return std::nullopt;
  return JsonDifference{path.empty() ? std::string("(whole file)") : path, a, b};
}

// A sweep.json written before a key existed is read as holding that key's default: every key
// added since (the task preset, new agent and task parameters) defaults to the behaviour the
// code had before it, so the folder's trials are what the current code gives with the default.
// A stored value that differs from today's request is still refused below.
void fill_added_keys(nlohmann::json& stored, const nlohmann::json& requested) {
  if (!stored.is_object()) return;
  if (!stored.contains("task"))
    stored["task"] = SweepPlan{}.task;  // the task before the key existed
  // What the names resolved to is recorded since the presets became data; the configurations
  // below still decide whether the folder holds this sweep.
  if (!stored.contains("presets") && requested.contains("presets")) {
    stored["presets"] = requested["presets"];
  }
  const auto configs = stored.find("configs");
  const auto wanted = requested.find("configs");
  if (configs == stored.end() || wanted == requested.end()) return;
  for (auto it = configs->begin(); it != configs->end(); ++it) {
    // Each configuration read as a run reads it, and written in today's tree: a key added
    // since takes its default, and a file of 0.2.0 (which held every key, spelled the old way)
    // loses the keys of what it did not choose, which had no effect. One that does not read
    // stays as stored, and differs below.
    TrainConfig cfg;
    try {
      params_from_json(cfg, it.value());
    } catch (const UsageError&) {
      continue;
    }
    it.value() = params_to_json(cfg);
  }
}

// The stored sweep.json against the requested plan; true if the request grows --trials.
bool check_stored_plan(const std::filesystem::path& json_path, const SweepPlan& plan,
                       const nlohmann::json& requested) {
  nlohmann::json stored = read_json_object(json_path, kSweepJsonIs);
  // More trials per cell may be asked for: seeds do not depend on --trials, so the finished
  // trials are the first ones of the larger sweep. Everything else must match.
  fill_added_keys(stored, requested);
  // The program's version is not part of the plan: a version that changes what a run gives
  // does so through the configurations compared below (CHANGELOG's [results]), so a sweep of
  // an older version is resumed by a newer one; sweep.json keeps the version it was begun by.
  if (stored.contains("version") && requested.contains("version")) {
    stored["version"] = requested["version"];
  }
  bool more_trials = false;
  // Read checked: 2^64 - 1 read as long long would wrap to -1, "fewer" trials than asked for.
  if (stored.contains("trials") && stored["trials"].is_number_integer() &&
      json_to<int>(stored["trials"], json_path.string() + ": key trials", 1,
                   std::numeric_limits<int>::max()) < plan.trials) {
    stored["trials"] = plan.trials;
    more_trials = true;
  }
  if (const auto d = first_difference(stored, requested)) {
    throw UsageError("--resume: " + json_path.string() + " differs from this sweep at '" + d->path +
                     "' (stored " + dump_short(d->stored) + ", requested " +
                     dump_short(d->requested) + ")");
  }
  return more_trials;
}

}  // namespace

std::optional<JsonDifference> first_difference(const nlohmann::json& stored,
                                               const nlohmann::json& requested) {
  return diff_at(stored, requested, "");
}

SweepResults open_sweep(const SweepPlan& plan, const std::filesystem::path& dir, bool resume) {
  const std::filesystem::path json_path = dir / kSweepJson;
  const std::filesystem::path trials_path = dir / kTrialsCsv;
  const std::filesystem::path journal_path = dir / kTrialsJournal;
  const nlohmann::json requested = plan_to_json(plan);
  const bool has_json = std::filesystem::exists(json_path);
  const bool has_trials = std::filesystem::exists(trials_path);
  const bool has_journal = std::filesystem::exists(journal_path);
  if (!resume && (has_json || has_trials || has_journal)) {
    throw UsageError("--out " + dir.string() + " already holds a sweep (" +
                     (has_json     ? json_path
                      : has_trials ? trials_path
                                   : journal_path)
                         .string() +
                     "); pass --resume to continue it or choose another --out");
  }
  if (resume && (has_trials || has_journal) && !has_json) {
    throw UsageError("--resume: " + (has_trials ? trials_path : journal_path).string() +
                     " exists but " + json_path.string() +
                     " is missing, so the sweep it belongs to is unknown");
  }
  if (!(resume && has_json)) {
    write_file_atomic(json_path, requested.dump(2) + "\n");
    return SweepResults(plan.tasks());
  }
  const bool more_trials = check_stored_plan(json_path, plan, requested);
  SweepResults results(plan.tasks());
  if (has_trials) results = parse_trials_csv(plan, read_file(trials_path), trials_path.string());
  // Trials finished after trials.csv was last rewritten (a crash, a kill -9, an MPI job ended by
  // a dead rank) are only in the journal.
  if (has_journal) merge_journal(plan, read_file(journal_path), journal_path.string(), results);
  if (more_trials) write_file_atomic(json_path, requested.dump(2) + "\n");
  return results;
}

StoredSweep read_sweep_dir(const std::filesystem::path& dir) {
  const std::filesystem::path json_path = dir / kSweepJson;
  if (!std::filesystem::exists(json_path)) {
    throw UsageError(json_path.string() + ": no such file (not a sweep folder)");
  }
  StoredSweep s;
  s.json = read_json_object(json_path, kSweepJsonIs);
  try {
    s.plan = plan_from_json(s.json, json_path.string());
  } catch (const UsageError& e) {
    // plan_from_json names the file and the key; say first what the file is not.
    throw UsageError(json_path.string() + ": not a sweep configuration (" + e.what() + ")");
  }
  try {
    s.plan.validate();
  } catch (const UsageError& e) {
    throw UsageError(json_path.string() + ": " + e.what());
  }
  const std::filesystem::path trials_path = dir / kTrialsCsv;
  s.results = std::filesystem::exists(trials_path)
                  ? parse_trials_csv(s.plan, read_file(trials_path), trials_path.string())
                  : SweepResults(s.plan.tasks());
  // A sweep that was stopped (kill -9, a dead MPI rank) or is running has finished trials that
  // trials.csv does not hold yet: they are in the journal, as --resume reads them.
  const std::filesystem::path journal_path = dir / kTrialsJournal;
  if (std::filesystem::exists(journal_path)) {
    s.journal_rows =
        merge_journal(s.plan, read_file(journal_path), journal_path.string(), s.results);
  }
  return s;
}

}  // namespace cac::tasks
