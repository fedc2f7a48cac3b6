// The presets as data: learner presets (presets/NAME.json) with a section per task they run on
// and the provenance of their numbers, aliases that keep the old names (a learner on a pinned
// task), and the task definitions (presets/tasks/NAME.json). presets/README.md has the format.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/tasks/cartpole/cartpole_trial.h"

namespace cac::tasks {

// The task a run uses when neither --task nor a config file nor an alias names one.
inline constexpr std::string_view kDefaultTask = "paper2014";

// A task: the protocol's rules (task.* keys) and the defaults of runs on it. (clang-tidy 14
// finds that its implicit move constructor may throw: every member's moves are noexcept.)
struct TaskDef {  // NOLINT(bugprone-exception-escape)
  std::string name;
  std::string summary;              // one line for --help and `cac presets`
  double default_dt = 0.01;         // [s] of `cac train` without --dt
  std::vector<double> default_dts;  // [s] of `cac sweep` without --dts
  std::string default_algo;         // the learner of `cac train` without --algo
  // The best learners found for the task, as measured (docs/results.md): "cac" the best CAC,
  // "any" the best of every learner; each a preset and the evidence (the interval that says
  // so). Either may be missing (not measured).
  struct Best {
    std::string preset;
    std::string evidence;
  };
  std::optional<Best> best_cac;
  std::optional<Best> best_any;
  nlohmann::json set;  // dotted key -> value: the rules
  std::string source;  // where the rules come from
  std::filesystem::path file;
};

// A learner preset with `extends` applied: its keys, and per task it runs on, the keys tuned
// for that task and where they come from.
struct LearnerPreset {
  std::string name;  // what --algo names (trial seeds derive from it)
  std::string summary;
  std::filesystem::path file;
  // An alias is an old name for a learner on a pinned task (cac-swingup = cac on swingup).
  std::string alias_preset;  // empty: not an alias
  std::string alias_task;
  nlohmann::json set = nlohmann::json::object();    // dotted key -> value
  nlohmann::json tasks = nlohmann::json::object();  // task -> {"set": {...}, "provenance": {...}}
  nlohmann::json provenance = nlohmann::json::object();
  std::vector<std::string> chain;  // this preset, then what it extends, and so on
  // The keys this file sets itself (of `set`, and per task of its section's set); the others
  // are inherited through `extends`: a key of an alternative the preset does not choose is
  // refused among its own and dropped among the inherited ones (it had no effect there).
  std::vector<std::string> own_set;
  std::map<std::string, std::vector<std::string>, std::less<>> own_tasks;
  // The task a run without --task picks when the preset does not run on paper2014: the first
  // of the tasks the nearest file of its chain gives a section of its own, so that a task added
  // to a root preset (inherited by the presets that null the root's other tasks) does not
  // become the default of a preset made for one task.
  std::string home_task;

  bool is_alias() const { return !alias_preset.empty(); }
  // The tasks it runs on, in the store's order (kDefaultTask first, then by name).
  std::vector<std::string> task_names() const;
  // Those whose section (or, for the task of its own provenance, the preset) records a tuning.
  std::vector<std::string> tuned_tasks() const;
  bool supports(std::string_view task) const { return tasks.contains(std::string(task)); }
};

// The preset files of one folder, read and checked once.
class PresetStore {
 public:
  // Reads dir/*.json (learners and aliases) and dir/tasks/*.json. Throws UsageError naming the
  // file and key of the first bad entry (files in name order), or the folder if either is
  // missing: a store with a bad file is refused whole, for every command.
  explicit PresetStore(const std::filesystem::path& dir);
  // The shipped presets: data_dir()/presets, read on first use (thread-safe).
  static const PresetStore& shipped();

  const std::filesystem::path& dir() const { return dir_; }
  // Throws UsageError "WHERE: unknown task 'T' (paper2014 | ...)"; `where` names the flag or
  // the file and key the name came from.
  const TaskDef& task(std::string_view name, std::string_view where = "--task") const;
  std::vector<std::string> task_names() const;  // kDefaultTask first, then by name
  std::string task_list(std::string_view separator) const;
  // Every shipped learner and alias name, sorted.
  std::vector<std::string> learner_names() const;
  // A shipped name, or a preset file (a name ending in .json): its preset with extends
  // applied (an alias as written, its target checked; resolve_learner follows it). A relative
  // alias.preset file is found in the folder of the preset that names it. Throws UsageError
  // naming `flag`, pointing to `cac presets` for an unknown name; a cycle through extends and
  // alias, or a chain of them more than 16 presets long, is one line naming the files.
  LearnerPreset learner(std::string_view name_or_file, std::string_view flag) const;

 private:
  // The presets being resolved, outermost first: a file met again closes a cycle.
  struct ResolutionStep {
    std::filesystem::path id;    // the canonical path
    std::filesystem::path file;  // as named, for messages
  };
  struct Resolution {
    std::vector<ResolutionStep> steps;
    std::vector<std::filesystem::path> visited;  // every file resolved through, in order
    bool files = false;                          // a preset file among them (not a shipped name)
  };
  // A shipped preset as resolved while the store was read, and the files its resolution went
  // through (itself first). A parent shared by many presets is resolved and checked once: the
  // copy is what resolving it again would give wherever those files are not on the chain yet
  // and the chain has room for them (else it is resolved again, for the message).
  struct Resolved {
    LearnerPreset preset;
    std::vector<std::filesystem::path> ids;
  };
  using Memo = std::map<std::string, Resolved, std::less<>>;
  // `fill`, while the store is read, receives every shipped preset resolved.
  LearnerPreset resolve(std::string_view name_or_file, std::string_view flag, Resolution& chain,
                        Memo* fill) const;
  LearnerPreset build(const nlohmann::json& raw, const std::filesystem::path& file,
                      Resolution& chain, Memo* fill) const;
  const nlohmann::json& raw(std::string_view name, std::string_view flag) const;

  std::filesystem::path dir_;
  std::map<std::string, TaskDef, std::less<>> tasks_;
  std::map<std::string, nlohmann::json, std::less<>> learners_;
  std::map<std::string, std::filesystem::path, std::less<>> files_;
  Memo resolved_;  // written by the constructor only: read by any thread after
};

// True for a preset given as a file (a name ending in .json) rather than a shipped name.
bool is_preset_file(std::string_view name);

// Applies dotted keys with JSON values ({"agent.actor.learning_rate": 2}) to cfg, the
// selectors first (base/params.h). A key of an alternative cfg does not choose is refused, or
// dropped if `own` is given and does not list it (an inherited key). Throws UsageError
// "WHERE: ..." naming the key for an unknown key or a wrong value.
void apply_keys(TrainConfig& cfg, const nlohmann::json& set, std::string_view where,
                const std::vector<std::string>* own = nullptr);
// The keys of a preset's section for `task` that the preset sets itself.
const std::vector<std::string>* own_section_keys(const LearnerPreset& p, std::string_view task);

}  // namespace cac::tasks
