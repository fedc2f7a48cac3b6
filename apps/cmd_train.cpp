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

#include "apps/cli_util.h"
#include "apps/commands.h"
#include "apps/gnuplot.h"
#include "apps/plot_scripts.h"
#include "base/csv.h"
#include "base/enum_names.h"
#include "base/error.h"
#include "base/fileio.h"
#include "base/interrupt.h"
#include "base/json_input.h"
#include "base/number.h"
#include "base/params.h"
#include "core/agent.h"
#include "tasks/cartpole_trial.h"
#include "tasks/task_presets.h"
#include "tasks/trial_limits.h"
#include "tasks/value_map.h"

namespace cac::app {

namespace {

namespace fs = std::filesystem;

// Numbers in messages and the plot title: six significant digits, as a stream prints them.
constexpr int kStreamDigits = 6;
// epochs.csv's balance times in 10 significant digits, the file's format since its first version.
constexpr int kEpochsDigits = 10;
// Epochs averaged for the "recent" balance time of the progress line.
constexpr std::size_t kRecentEpochs = 100;
// Top-level keys of config.json besides the parameter tree ("task", "agent").
constexpr const char* kRunKeys[] = {"algo", "task_preset", "dt", "seed", "max_epochs", "version"};

struct TrainArgs {
  std::string algo;  // empty: the task's default algorithm
  std::string task{tasks::kDefaultTask};
  std::string dt_text;  // empty: the task preset's default
  std::string seed_text = "1";
  std::string max_epochs_text = std::to_string(tasks::kDefaultMaxEpochs);
  std::string config_file;
  std::vector<std::string> sets;
  std::string out = "out/train";
  bool quiet = false;
  bool list_params = false;
  CLI::Option* algo_opt = nullptr;
  CLI::Option* task_opt = nullptr;
  CLI::Option* dt_opt = nullptr;
  CLI::Option* seed_opt = nullptr;
  CLI::Option* max_epochs_opt = nullptr;
};

// What a run is: algorithm, dt, seed, epoch budget and every parameter.
struct RunSpec {
  std::string algo;
  std::string task;  // the task preset
  double dt = 0.0;
  std::uint64_t seed = 0;
  int max_epochs = 0;
  tasks::TrainConfig cfg;
};

double check_dt(double dt, const std::string& where) {
  tasks::check_dt(dt, where);
  return dt;
}

int check_max_epochs(long long n, const std::string& where) {
  if (n < 1 || n > 1000000000LL) {
    throw UsageError(where + ": max epochs must be in [1, 1e9], got " + std::to_string(n));
  }
  return static_cast<int>(n);
}

std::uint64_t check_seed(long long s, const std::string& where) {
  if (s < 0) throw UsageError(where + ": seed must be >= 0, got " + std::to_string(s));
  return static_cast<std::uint64_t>(s);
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

// Precedence: flags > config file > preset defaults; --set applies last, in order.
RunSpec resolve(const TrainArgs& a) {
  RunSpec r;
  std::optional<nlohmann::json> file;
  if (!a.config_file.empty()) file = read_config(a.config_file);
  const std::string where = "--config " + a.config_file;
  try {
    r.algo = a.algo;
    // The algorithm is not a plain setting: the file's may replace the default, never --algo.
    if (const auto* j = file_setting(false, file, "algo")) {
      const auto file_algo = json_to<std::string>(*j, where + " key algo");
      // The file's parameters would override the preset of --algo, silently mislabelling the
      // run; a different algorithm is therefore asked for with --algo alone.
      if (a.algo_opt->count() > 0 && file_algo != a.algo) {
        throw UsageError("--algo " + a.algo + " conflicts with " + where + " (algo " + file_algo +
                         "); drop one of them");
      }
      r.algo = file_algo;
    }
    // Like the algorithm: a file's task preset may replace the default, never --task.
    r.task = a.task;
    if (const auto* j = file_setting(false, file, "task_preset")) {
      const auto file_task = json_to<std::string>(*j, where + " key task_preset");
      if (a.task_opt->count() > 0 && file_task != a.task) {
        throw UsageError("--task " + a.task + " conflicts with " + where + " (task_preset " +
                         file_task + "); drop one of them");
      }
      r.task = file_task;
    }
    const tasks::TaskPreset& task = tasks::task_preset(r.task);
    if (r.algo.empty()) r.algo = task.default_algo;  // neither --algo nor the file's
    // Flag > file > the task's default, as sweep.json for `cac sweep` (file_setting).
    r.dt = a.dt_opt->count() == 0 ? task.default_dt
                                  : check_dt(parse_double("--dt", a.dt_text), "--dt");
    if (const auto* j = file_setting(a.dt_opt->count() > 0, file, "dt")) {
      r.dt = check_dt(json_to<double>(*j, where + " key dt"), where + " key dt");
    }
    r.seed = check_seed(parse_int("--seed", a.seed_text), "--seed");
    if (const auto* j = file_setting(a.seed_opt->count() > 0, file, "seed")) {
      r.seed = check_seed(json_to<long long>(*j, where + " key seed"), where + " key seed");
    }
    r.max_epochs = check_max_epochs(parse_int("--max-epochs", a.max_epochs_text), "--max-epochs");
    if (const auto* j = file_setting(a.max_epochs_opt->count() > 0, file, "max_epochs")) {
      r.max_epochs = check_max_epochs(json_to<long long>(*j, where + " key max_epochs"),
                                      where + " key max_epochs");
    }
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(where +
                     ": wrong type of algo, task_preset, dt, seed or max_epochs: " + e.what());
  }
  r.cfg = tasks::preset(r.algo, r.task);
  if (file) {
    nlohmann::json params = *file;
    for (const char* k : kRunKeys) params.erase(k);
    try {
      params_from_json(r.cfg, params);
    } catch (const UsageError& e) {
      throw UsageError(where + ": " + e.what());
    }
  }
  for (const auto& s : a.sets) apply_setting(r.cfg, s);
  // Every refusal of the trial now, before config.json is written.
  tasks::check_trial(r.cfg, r.dt, "--dt");
  return r;
}

nlohmann::json config_json(const RunSpec& r) {
  nlohmann::json j = params_to_json(r.cfg);
  j["algo"] = r.algo;
  j["task_preset"] = r.task;
  j["dt"] = r.dt;
  j["seed"] = r.seed;
  j["max_epochs"] = r.max_epochs;
  j["version"] = CAC_VERSION;
  return j;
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
  tasks::CartPoleTask task(r.cfg.task, r.dt);
  CsvTable csv{"theta", "theta_dot", "value", "action"};
  for (const auto& p : tasks::value_map(agent, task, tasks::ValueMapGrid{})) {
    csv.add(format_significant(p.theta, kEpochsDigits))
        .add(format_significant(p.theta_dot, kEpochsDigits));
    csv.add(format_significant(p.value, kEpochsDigits))
        .add(format_significant(p.action, kEpochsDigits));
    csv.end_row();
  }
  write_file_atomic(out / "value_map.csv", csv.text());
  const std::string why = run_gnuplot(
      value_map_script(out / "value_map.csv", r.algo + ", seed " + std::to_string(r.seed)),
      out / "value_map.png");
  if (!why.empty() && !quiet) std::cerr << "cac train: warning: " << why << "\n";
}

// "success after N epochs" | "no success in N epochs".
std::string outcome_text(const tasks::TrialResult& t) {
  return t.success() ? "success after " + std::to_string(*t.epochs_to_success) + " epochs"
                     : "no success in " + std::to_string(t.epochs) + " epochs";
}

std::string curve_title(const RunSpec& r, const tasks::TrialResult& t) {
  return r.algo + ", dt = " + format_significant(r.dt, kStreamDigits) + " s, seed " +
         std::to_string(r.seed) + ": " + outcome_text(t);
}

// Every --set key with its effective value and its documentation, one per line.
void print_params(const RunSpec& r) {
  tasks::TrainConfig cfg = r.cfg;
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
  res["algo"] = r.algo;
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
  const RunSpec r = resolve(a);
  if (a.list_params) {
    print_params(r);
    return;
  }
  const fs::path out = out_dir("--out", a.out);
  ensure_directory(out);
  // Written first, so that even a diverged run leaves what is needed to reproduce it.
  write_file_atomic(out / "config.json", config_json(r).dump(2) + "\n");

  Progress progress(a.quiet);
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
    if (!progress.due()) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << "epoch " << e.epoch << "  best " << best_s
       << " s  recent " << recent_sum / static_cast<double>(recent.size()) << " s  "
       << std::setprecision(0) << (el > 0 ? e.epoch / el : 0.0) << " epochs/s";
    progress.print(os.str());
  };
  std::vector<tasks::EpochRecord> log;  // kept here too, to write what ran if the learner diverges
  auto record = [&](const tasks::EpochRecord& e) {
    log.push_back(e);
    on_epoch(e);
    throw_if_interrupted();  // after the epoch is logged: it finished
  };
  tasks::TrialResult t;
  try {
    t = tasks::run_trial(r.cfg, r.dt, r.seed, r.max_epochs, record);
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

  write_file_atomic(out / "epochs.csv", epochs_csv(t.log));
  core::save_agent(*t.agent, out / "policy.json");
  write_file_atomic(out / "result.json", result_json(r, t).dump(2) + "\n");
  if (r.cfg.task.free_joint) write_value_map(r, *t.agent, out, a.quiet);

  const std::string why = run_gnuplot(
      learning_curve_script(out / "epochs.csv", curve_title(r, t), r.cfg.task.success_s, t.epochs),
      out / "learning_curve.png");
  if (!why.empty() && !a.quiet) std::cerr << "cac train: warning: " << why << "\n";
  if (!a.quiet) {
    std::cout << r.algo << " dt=" << r.dt << " seed=" << r.seed << ": " << outcome_text(t) << ", "
              << t.steps << " steps, " << t.wall_s << " s -> " << out.string() << "\n";
  }
}

void setup_train(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  std::string algos;
  for (const auto& n : tasks::preset_names()) algos += (algos.empty() ? "" : "|") + n;
  auto* sub = app.add_subcommand(
      "train", "Train one agent on the cart-pole (one trial of the paper's §IV-A)");
  args->algo_opt = sub->add_option(
      "--algo", args->algo,
      "algorithm preset: " + algos + " (default: the task's, cac-rbf-ct for paper2014, else cac)");
  args->task_opt = sub->add_option("--task", args->task,
                                   "task preset: " + tasks::task_preset_list("|") +
                                       " (default paper2014), applied before "
                                       "--config and --set");
  args->dt_opt = sub->add_option("--dt", args->dt_text,
                                 "control step [s] (default: the task's, 0.01 for paper2014 and "
                                 "0.02 for bsa1983)");
  args->seed_opt = sub->add_option("--seed", args->seed_text, "trial seed (default 1)");
  args->max_epochs_opt = sub->add_option("--max-epochs", args->max_epochs_text,
                                         "reject the trial after this many epochs (default 40000)");
  sub->add_option("--config", args->config_file,
                  "JSON configuration (e.g. a run's config.json); flags override it");
  sub->add_option("--set", args->sets,
                  "override one parameter, KEY=VALUE (e.g. agent.actor.noise_std=0.05)");
  sub->add_option("--out", args->out, "output directory (default out/train)");
  sub->add_flag("--quiet", args->quiet, "no progress or summary output");
  sub->add_flag("--list-params", args->list_params,
                "print every --set key with its effective value and units, then exit");
  sub->callback([args]() { run_train(*args); });
}

}  // namespace

CAC_REGISTER_COMMAND("train", 30, setup_train)

}  // namespace cac::app
