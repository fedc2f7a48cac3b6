// The one place a run is resolved: what the command line (or the Python keywords) asked for,
// a configuration file, the learner preset on its task, and --set, in that precedence, to the
// full configuration of a trial with its dt, seed and epoch limit. `cac train`, `cac sweep`,
// `cac render` and the Python module all call it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/presets/preset_store.h"

namespace cac::tasks {

// A learner preset on a task: the configuration before a config file and --set.
struct LearnerRun {
  std::string algo;    // the name asked for (an alias, a preset, a file's name): seeds and labels
  std::string preset;  // the preset whose keys were used (an alias's target); a file's path
  std::string task;    // the task it runs on
  std::string tuned_for;  // the task section whose tuned keys were applied
  TrainConfig cfg;
};

// `algo` (a name or a .json file) on `task` (nullopt: an alias's pinned task, else paper2014 if
// the preset runs on it, else the preset's first task), with the preset's section for
// `tuned_for` (nullopt: the task's own). The configuration is: defaults, the preset's keys, the
// task's rules, the section's keys. Throws UsageError naming `flag` for an unknown name, an
// alias asked for on another task, or a task the preset does not run on (naming the ones it runs
// on).
LearnerRun resolve_learner(const PresetStore& store, std::string_view algo,
                           const std::optional<std::string>& task,
                           const std::optional<std::string>& tuned_for,
                           std::string_view flag = "--algo");

// The shipped preset `algo` on its own task (an alias's, else paper2014) or on `task`: the
// configuration resolve_learner gives, for code and tests that need one directly.
TrainConfig preset(std::string_view algo);
TrainConfig preset(std::string_view algo, std::string_view task);
// Every shipped learner preset and alias name, sorted.
std::vector<std::string> preset_names();

// Largest epoch budget a run accepts: at a millisecond an epoch, 11 days.
inline constexpr long long kMaxRunEpochs = 1000000000LL;

// What a run's caller gave; nullopt (or empty) = not given.
struct RunRequest {
  std::optional<std::string> algo;
  std::optional<std::string> task;
  std::optional<std::string> tuned_for;
  std::optional<double> dt;  // [s]
  std::optional<std::uint64_t> seed;
  std::optional<long long> max_epochs;
  std::optional<std::string> config_file;  // a config.json (parameters and run keys)
  std::vector<std::string> sets;           // KEY=VALUE, applied last, in order
  // How the caller names them in messages ("--dt" on the CLI, "dt" in Python).
  std::string dt_name = "--dt";
  std::string seed_name = "--seed";
  std::string max_epochs_name = "--max-epochs";
};

// A resolved training run: what `cac train` runs and writes to config.json.
struct ResolvedRun {
  LearnerRun learner;
  double dt = 0.0;  // [s]
  std::uint64_t seed = 0;
  int max_epochs = kDefaultMaxEpochs;

  const std::string& algo() const { return learner.algo; }
  const TrainConfig& cfg() const { return learner.cfg; }
  // config.json: every parameter and the run keys (algo, preset, task_preset, tuned_for, dt,
  // seed, max_epochs, version).
  nlohmann::json config_json(std::string_view version) const;
};

// Flags > config file > preset defaults; --set last (the selectors first, base/params.h); a
// --set key of an alternative the run does not choose is refused, naming the alternative that
// owns it; then every refusal of the trial (check_trial), so nothing is written for a run that
// cannot start. Throws UsageError naming the flag, file or key.
ResolvedRun resolve_run(const RunRequest& request,
                        const PresetStore& store = PresetStore::shipped());

// A configuration file read beside a saved agent (`cac render --policy` with the config.json of
// its training, or --config): a learner it names in its agent tree (agent.algo) must be the
// agent's `agent_algo`, or the agent would run on another learner's task settings under that
// learner's name. Throws UsageError "WHERE: key agent.algo A conflicts with AGENT_WHERE (a B
// learner); drop one of them".
void check_config_learner(const nlohmann::json& config, const std::string& where,
                          std::string_view agent_algo, const std::string& agent_where);

// Top-level keys of config.json besides the parameter tree ("task", "agent").
inline constexpr std::string_view kRunKeys[] = {"algo", "preset", "task_preset", "tuned_for",
                                                "dt",   "seed",   "max_epochs",  "version"};

}  // namespace cac::tasks
