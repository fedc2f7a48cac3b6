// `cac train`: one headless training trial on the cart-pole (the protocol of tasks/
// cartpole_trial.h), writing result.json, epochs.csv, policy.json, config.json and a plot.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/apps/gnuplot.h"
#include "cac/apps/plot_scripts.h"
#include "cac/apps/task_help.h"
#include "cac/base/csv.h"
#include "cac/base/enum_names.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/interrupt.h"
#include "cac/base/json_input.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/agent.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/cartpole/value_map.h"
#include "cac/tasks/presets/run_resolver.h"

namespace cac::app {

namespace {

namespace fs = std::filesystem;

// Numbers in messages and the plot title: six significant digits, as a stream prints them.
constexpr int kStreamDigits = 6;
// epochs.csv's balance times in 10 significant digits, the file's format since its first version.
constexpr int kEpochsDigits = 10;
// What a run writes into --out: an earlier run's are refused (or removed with --overwrite).
const std::vector<std::string> kTrainFiles{"config.json",  "epochs.csv",         "result.json",
                                           "policy.json",  "learning_curve.png", "value_map.csv",
                                           "value_map.png"};
// Epochs averaged for the "recent" balance time of the progress line.
constexpr std::size_t kRecentEpochs = 100;

struct TrainArgs {
  std::string algo;  // empty: the task's default algorithm
  std::string task{tasks::kDefaultTask};
  std::string dt_text;  // empty: the task preset's default
  std::string seed_text = "1";
  std::string max_epochs_text;
  std::string tuned_for;
  std::string config_file;
  std::vector<std::string> sets;
  std::string out = "out/train";
  bool quiet = false;
  bool overwrite = false;
  std::string progress_interval;  // empty: the default
  bool list_params = false;
  CLI::Option* algo_opt = nullptr;
  CLI::Option* task_opt = nullptr;
  CLI::Option* dt_opt = nullptr;
  CLI::Option* seed_opt = nullptr;
  CLI::Option* max_epochs_opt = nullptr;
  CLI::Option* tuned_for_opt = nullptr;
};

using RunSpec = tasks::ResolvedRun;

// The command line as the resolver's request: a flag counts only where it was given.
tasks::RunRequest request(const TrainArgs& a) {
  tasks::RunRequest q;
  if (a.algo_opt->count() > 0) q.algo = a.algo;
  if (a.task_opt->count() > 0) q.task = a.task;
  if (a.tuned_for_opt->count() > 0) q.tuned_for = a.tuned_for;
  if (a.dt_opt->count() > 0) q.dt = parse_double("--dt", a.dt_text);
  if (a.seed_opt->count() > 0) q.seed = parse_seed("--seed", a.seed_text);
  if (a.max_epochs_opt->count() > 0) q.max_epochs = parse_int("--max-epochs", a.max_epochs_text);
  if (!a.config_file.empty()) q.config_file = a.config_file;
  q.sets = a.sets;
  return q;
}

std::string epochs_csv(const std::vector<tasks::EpochRecord>& log) {
  // New columns come last (return, then failure), so that readers of the first ones keep
  // working.
  CsvTable csv{"epoch", "steps", "balanced_s", "outcome", "return", "failure"};
  for (const auto& e : log) {
    csv.add(e.epoch).add(e.steps).add(format_significant(e.balanced_s, kEpochsDigits));
    csv.add(e.success ? "success" : "fail");
    csv.add(format_significant(e.episode_return, kEpochsDigits));
    csv.add(enum_name(e.failure));
    csv.end_row();
  }
  return csv.text();
}

// The swing-up's value map (docs/swingup.md): V and the greedy action over (theta, theta_dot)
// with the cart at rest in the middle, as value_map.csv and value_map.png. Read after saving:
// the map changes the agent's traces, not its weights.
void write_value_map(const RunSpec& r, core::Agent& agent, const fs::path& out, bool quiet) {
  tasks::CartPoleTask task(r.cfg().task, r.dt);
  CsvTable csv{"theta", "theta_dot", "value", "action"};
  for (const auto& p : tasks::value_map(agent, task, tasks::ValueMapGrid{})) {
    csv.add(format_significant(p.theta, kEpochsDigits))
        .add(format_significant(p.theta_dot, kEpochsDigits));
    csv.add(format_significant(p.value, kEpochsDigits))
        .add(format_significant(p.action, kEpochsDigits));
    csv.end_row();
  }
  write_file_atomic(out / "value_map.csv", csv.text());
  const std::string why =
      run_gnuplot(value_map_script(csv.text(), r.algo() + ", seed " + std::to_string(r.seed)),
                  out / "value_map.png");
  if (!why.empty() && !quiet) std::cerr << "cac train: warning: " << excerpt_path(why) << "\n";
}

// "cac on paper2014" or "cac-swingup = cac on swingup", "tuned for T" when it differs.
std::string run_label(const RunSpec& r) {
  const tasks::LearnerRun& l = r.learner;
  std::string s = (l.preset != l.algo ? l.preset + " " : std::string()) + "on " + l.task;
  if (l.tuned_for != l.task) s += ", tuned for " + l.tuned_for;
  return s;
}

// "success after N epochs" | "no success in N epochs".
std::string outcome_text(const tasks::TrialResult& t) {
  return t.success() ? "success after " + std::to_string(*t.epochs_to_success) + " epochs"
                     : "no success in " + std::to_string(t.epochs) + " epochs";
}

std::string curve_title(const RunSpec& r, const tasks::TrialResult& t) {
  return r.algo() + ", dt = " + format_significant(r.dt, kStreamDigits) + " s, seed " +
         std::to_string(r.seed) + ": " + outcome_text(t);
}

// Every --set key with its effective value and its documentation, one per line.
void print_params(const RunSpec& r) {
  const tasks::TrainConfig& cfg = r.cfg();
  const nlohmann::json values = params_to_json(cfg);
  for (const auto& [key, doc] : param_keys(cfg)) {
    std::string path = "/" + key;
    std::replace(path.begin(), path.end(), '.', '/');
    const nlohmann::json::json_pointer ptr(path);
    std::cout << key << " = " << values.at(ptr).dump() << "  # " << doc << "\n";
  }
}

nlohmann::json result_json(const RunSpec& r, const tasks::TrialResult& t) {
  nlohmann::json res;
  res["algo"] = r.algo();
  res["preset"] = r.learner.preset;
  res["task"] = r.learner.task;
  res["dt"] = r.dt;
  res["seed"] = r.seed;
  res["success"] = t.success();
  res["epochs_to_success"] =
      t.epochs_to_success ? nlohmann::json(*t.epochs_to_success) : nlohmann::json(nullptr);
  res["epochs"] = t.epochs;
  res["steps"] = t.steps;
  res["wall_s"] = t.wall_s;
  res["steps_per_s"] = t.wall_s > 0 ? static_cast<double>(t.steps) / t.wall_s : 0.0;
  res["max_epochs"] = r.max_epochs;
  res["version"] = CAC_VERSION;
  return res;
}

void run_train(const TrainArgs& a) {
  const double record_interval = progress_interval(a.progress_interval);
  const RunSpec r = tasks::resolve_run(request(a));
  if (a.list_params) {
    print_params(r);
    return;
  }
  const OutDir claim(out_dir("--out", a.out), "train", kTrainFiles, a.overwrite);
  const fs::path& out = claim.path();
  // Written first, so that even a diverged run leaves what is needed to reproduce it.
  write_file_atomic(out / "config.json", r.config_json(CAC_VERSION).dump(2) + "\n");

  // The epoch budget is a cap: most runs stop at success long before it.
  Progress progress({a.quiet, record_interval, "cac train", "epochs", true});
  double best_s = 0.0;
  double recent_sum = 0.0;
  std::deque<double> recent;
  const auto t0 = std::chrono::steady_clock::now();
  auto on_epoch = [&](const tasks::EpochRecord& e) {
    best_s = std::max(best_s, e.balanced_s);
    recent.push_back(e.balanced_s);
    recent_sum += e.balanced_s;
    if (recent.size() > kRecentEpochs) {
      recent_sum -= recent.front();
      recent.pop_front();
    }
    progress.update(e.epoch, r.max_epochs, [&] {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::ostringstream os;
      os << std::fixed << std::setprecision(2) << "epoch " << e.epoch << "  best " << best_s
         << " s  recent " << recent_sum / static_cast<double>(recent.size()) << " s  "
         << std::setprecision(0) << (el > 0 ? e.epoch / el : 0.0) << " epochs/s";
      return os.str();
    });
  };
  std::vector<tasks::EpochRecord> log;  // kept here too, to write what ran if the learner diverges
  auto record = [&](const tasks::EpochRecord& e) {
    log.push_back(e);
    on_epoch(e);
    throw_if_interrupted();  // after the epoch is logged: it finished
  };
  tasks::TrialResult t;
  try {
    t = tasks::run_trial(r.cfg(), r.dt, r.seed, r.max_epochs, record);
  } catch (const RuntimeFailure&) {
    progress.finish();
    // The finished epochs are all finite; no result.json or policy.json: there is no result.
    write_file_atomic(out / "epochs.csv", epochs_csv(log));
    throw;
  } catch (const Interrupted&) {
    progress.finish();
    write_file_atomic(out / "epochs.csv", epochs_csv(log));  // likewise: what finished
    throw;
  }
  progress.finish();

  const std::string epochs_text = epochs_csv(t.log);
  write_file_atomic(out / "epochs.csv", epochs_text);
  core::save_agent(*t.agent, out / "policy.json");
  write_file_atomic(out / "result.json", result_json(r, t).dump(2) + "\n");
  if (r.cfg().task.free_joint) write_value_map(r, *t.agent, out, a.quiet);

  const std::string why = run_gnuplot(
      learning_curve_script(epochs_text, curve_title(r, t), r.cfg().task.success_s, t.epochs),
      out / "learning_curve.png");
  if (!why.empty() && !a.quiet) std::cerr << "cac train: warning: " << excerpt_path(why) << "\n";
  if (!a.quiet) {
    // The preset's name and the folder come from the input: no control byte reaches the terminal.
    std::ostringstream line;
    line << r.algo() << " (" << run_label(r) << ") dt=" << r.dt << " seed=" << r.seed << ": "
         << outcome_text(t) << ", " << t.steps << " steps, " << t.wall_s << " s -> " << out.string()
         << "\n";
    std::cout << terminal_text(line.str());
  }
}

void setup_train(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto* sub = app.add_subcommand(
      "train", "Train one agent on the cart-pole (one trial of the paper's §IV-A)");
  args->algo_opt = sub->add_option("--algo", args->algo);
  describe_on_help(args->algo_opt,
                   "learner preset: a name or a preset file NAME.json (default: the task's)", [] {
                     return "learner preset: a name (`cac presets` lists them) or a preset file "
                            "NAME.json (default: the task's; " +
                            per_task([](const tasks::TaskDef& t) { return t.default_algo; }) + ")";
                   });
  args->task_opt = sub->add_option("--task", args->task);
  describe_on_help(args->task_opt, "task (default " + std::string(tasks::kDefaultTask) + ")", [] {
    return "task: " + task_choices() + " (default " + std::string(tasks::kDefaultTask) +
           ", or the one an old alias names), applied before --config and --set";
  });
  args->tuned_for_opt =
      sub->add_option("--tuned-for", args->tuned_for,
                      "use the preset's values tuned for this task (default: --task's own; e.g. "
                      "cac-ct's paper2014 values on --task long)");
  args->dt_opt = sub->add_option("--dt", args->dt_text);
  describe_on_help(args->dt_opt, "control step [s] (default: the task's)", [] {
    return "control step [s] (default: the task's; " +
           per_task([](const tasks::TaskDef& t) { return format_double(t.default_dt); }) + ")";
  });
  args->seed_opt = sub->add_option("--seed", args->seed_text, "trial seed (default 1)");
  args->max_epochs_opt = sub->add_option("--max-epochs", args->max_epochs_text,
                                         "reject the trial after this many epochs (default 40000)");
  sub->add_option("--config", args->config_file,
                  "JSON configuration (e.g. a run's config.json); flags override it");
  sub->add_option("--set", args->sets,
                  "override one parameter, KEY=VALUE, repeatable (--list-params lists the keys)");
  sub->add_option("--out", args->out, "output directory (default out/train)");
  sub->add_flag("--quiet", args->quiet, "no progress or summary output");
  sub->add_flag("--overwrite", args->overwrite,
                "replace the results of an earlier run in --out (refused otherwise)");
  add_progress_interval_option(sub, args->progress_interval);
  sub->add_flag("--list-params", args->list_params,
                "print every --set key with its effective value and units, then exit");
  sub->callback([args]() { run_train(*args); });
}

}  // namespace

CAC_REGISTER_COMMAND("train", 30, setup_train)

}  // namespace cac::app
