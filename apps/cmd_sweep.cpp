// `cac sweep`: the Figure 2 reproduction. Builds the sweep plan from the flags and the
// algorithm presets, runs it with the engine of tasks/sweep/sweep.h on cart-pole trials, shows
// progress, then prints the summary and draws DIR/fig2.png.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <future>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/apps/plot_scripts.h"
#include "cac/apps/task_help.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/interrupt.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/presets/preset_store.h"
#include "cac/tasks/presets/run_resolver.h"
#include "cac/tasks/presets/sweep_learners.h"
#include "cac/tasks/sweep/sweep.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_request.h"
#ifdef CAC_WITH_MPI
#include "cac/tasks/sweep/sweep_mpi.h"
#endif

namespace cac::app {
namespace {

constexpr const char* kDefaultAlgos = "cac,pg";
constexpr int kDefaultTrials = 20;        // per (algo, dt): the paper's n
constexpr int kDefaultMaxEpochs = 40000;  // the paper's "stuck" limit (spec §5)
constexpr const char* kDefaultOutDir = "out/sweep";

struct SweepArgs {
  std::string algos = kDefaultAlgos;
  std::string task{tasks::kDefaultTask};
  std::string tuned_for;
  std::string dts;  // empty: the task preset's default
  // Counts as text, parsed by parse_int_option: the parser's own message would quote a
  // 309-digit value whole.
  std::string trials = std::to_string(kDefaultTrials);
  std::string seed = "1";  // text: a negative or overflowing seed must not wrap around
  std::string max_epochs = std::to_string(kDefaultMaxEpochs);
  std::string threads;  // hardware concurrency unless --threads is given
  std::string out = kDefaultOutDir;
  bool resume = false;
  std::vector<std::string> sets;
  bool quiet = false;
  std::string baseline;           // empty: the first algorithm
  std::string progress_interval;  // empty: the default
  bool stats = false;
};

// "sweep 12/80 (2 running) | cac 6/6 ok | pg 4/6 ok | 1m23s, ETA 5m10s"
std::string progress_line(const tasks::SweepPlan& plan, const tasks::SweepProgress& p) {
  std::string line = "sweep " + std::to_string(p.done) + "/" + std::to_string(p.total) + " (" +
                     std::to_string(p.running) + " running)";
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    line += " | " + plan.algos[a] + " " + std::to_string(p.algo_successes[a]) + "/" +
            std::to_string(p.algo_done[a]) + " ok";
    if (p.algo_diverged[a] > 0) line += " (" + std::to_string(p.algo_diverged[a]) + " diverged)";
  }
  line += " | " + duration_text(p.elapsed_s);
  // Trials differ in length, so this is the mean pace of this run so far, nothing better.
  if (p.done_this_run > 0 && p.done < p.total) {
    line += ", ETA " + duration_text(p.elapsed_s / p.done_this_run * (p.total - p.done));
  }
  return line;
}

// The plan from the flags. With --resume, flags left out are those of the stored sweep:
// `cac sweep --out DIR --resume` continues whatever DIR holds; flags that are given must match.
tasks::SweepPlan make_plan(const SweepArgs& args, const std::function<bool(const char*)>& given) {
  const std::filesystem::path dir = out_dir("--out", args.out);
  tasks::PlanRequest q;
  if (given("--algos")) q.algos = parse_string_list("--algos", args.algos);
  if (given("--task")) q.task = args.task;
  if (given("--tuned-for")) q.tuned_for = args.tuned_for;
  if (given("--dts")) {
    q.dts = args.dts.empty() ? std::vector<double>() : parse_double_list("--dts", args.dts);
  }
  if (given("--trials")) q.trials = parse_int_option("--trials", args.trials);
  if (given("--seed")) q.seed = parse_seed("--seed", args.seed);
  if (given("--max-epochs")) q.max_epochs = parse_int_option("--max-epochs", args.max_epochs);
  if (given("--set")) q.sets = args.sets;
  tasks::PlanDefaults defaults;
  defaults.algos = parse_string_list("--algos", kDefaultAlgos);
  defaults.trials = kDefaultTrials;
  defaults.max_epochs = kDefaultMaxEpochs;
  defaults.task = [](const std::vector<std::string>& algos) {
    return tasks::sweep_task(tasks::PresetStore::shipped(), algos);
  };
  defaults.dts = [](const std::string& task, const std::string& where) {
    return tasks::PresetStore::shipped().task(task, where).default_dts;
  };
  tasks::SweepPlan plan = tasks::request_plan(
      q, defaults, args.resume ? tasks::read_stored_plan(dir) : std::nullopt, dir);
  plan.version = CAC_VERSION;
  return plan;
}

// One cart-pole trial of the sweep, on its own copy of the configuration (as run_trial's
// thread-safety contract asks: nothing is shared between concurrent trials).
// NOLINTNEXTLINE(performance-unnecessary-value-param): the copy is the point
tasks::TrialRecord cartpole_trial(tasks::TrainConfig cfg, const tasks::TrialTask& t,
                                  int max_epochs) {
  const auto t0 = std::chrono::steady_clock::now();
  tasks::TrialRecord o;
  // Completed epochs and their steps, for a trial that diverges before returning its log.
  const auto count_epoch = [&o](const tasks::EpochRecord& e) {
    o.epochs = e.epoch;
    o.steps += e.steps;
    throw_if_interrupted();  // the trial is dropped: --resume runs it again, whole
  };
  try {
    const tasks::TrialResult r = tasks::run_trial(cfg, t.dt, t.seed, max_epochs, count_epoch);
    o.outcome = r.outcome;
    o.epochs_to_success = r.epochs_to_success;
    o.epochs = r.epochs;
    o.steps = r.steps;
    o.wall_s = r.wall_s;
  } catch (const RuntimeFailure&) {
    // run_trial's only runtime failure is a diverged learner or physics. That is an outcome
    // of this (algo, dt, seed) — a trial that did not learn, as stuck ones — not a fault of
    // the sweep: stopping would make it unfinishable, since a resume diverges again.
    // epochs counts the epoch that diverged; steps only the completed epochs.
    o.outcome = tasks::TrialOutcome::Diverged;
    o.epochs += 1;
    o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return o;
}

// The warning about diverged trials, the summary table, fig2.png and the closing line.
// `workers`: where the trials ran ("2 threads", "2 ranks x 1 thread").
void report_sweep(const tasks::SweepPlan& plan, const tasks::SweepRun& run,
                  const std::filesystem::path& dir, const std::string& workers) {
  int diverged = 0;
  for (const auto& r : run.results) diverged += (r && r->diverged()) ? 1 : 0;
  if (diverged > 0) {
    std::cerr << "cac: warning: " << diverged << " of " << run.results.size()
              << " trials diverged (outcome 'diverged' in trials.csv), counted as failures; "
                 "rerun one with cac train --seed to see where\n";
  }
  // The engine's last write holds these results: printed from the file, not recomputed
  // (its bootstraps are the summary's main cost).
  // Algorithm names come from presets, maybe another person's files: no control byte of
  // theirs reaches the terminal.
  std::cout << terminal_text(read_file(dir / tasks::kSummaryMd));
  const std::string plot_error = plot_fig2(plan, run.results, dir / tasks::kFigurePng);
  if (!plot_error.empty()) std::cerr << "cac: warning: " << excerpt_path(plot_error) << "\n";
  std::cout << "\nsweep: " << run.results.size() << " trials (" << run.resumed
            << " from a previous run, " << run.ran << " run now on " << workers << ") in "
            << duration_text(run.wall_s) << "; wrote " << terminal_text(dir.string())
            << "/{sweep.json,trials.csv,summary.csv,summary.md,comparison.csv"
            << (plot_error.empty() ? ",fig2.png" : "") << "}\n";
}

// The configurations the plan stores (what every rank runs: resolved once, on rank 0).
std::vector<tasks::TrainConfig> stored_configs(const tasks::SweepPlan& plan) {
  std::vector<tasks::TrainConfig> configs;
  for (const auto& algo : plan.algos) {
    tasks::TrainConfig cfg;
    params_from_json(cfg, plan.configs.at(algo));
    configs.push_back(cfg);
  }
  return configs;
}

std::string threads_text(int n) { return std::to_string(n) + (n == 1 ? " thread" : " threads"); }

// The plan with every algorithm's effective configuration stored in it.
tasks::SweepPlan configured_plan(const SweepArgs& args,
                                 const std::function<bool(const char*)>& given) {
  tasks::SweepPlan plan = make_plan(args, given);
  const std::vector<tasks::LearnerRun> learners = tasks::sweep_learners(
      tasks::PresetStore::shipped(), plan.algos, plan.task, plan.tuned_for, plan.sets);
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    // Every trial's refusal now, before DIR holds anything: a sweep that stopped at its first
    // trial would leave a sweep.json that refuses every later run.
    for (const double dt : plan.dts) tasks::check_trial(learners[a].cfg, dt, "--dts");
    plan.configs[plan.algos[a]] = params_to_json(learners[a].cfg);
    plan.presets[plan.algos[a]] = {{"preset", learners[a].preset},
                                   {"task", learners[a].task},
                                   {"tuned_for", learners[a].tuned_for}};
  }
  return plan;
}

int thread_count(const SweepArgs& args, const std::function<bool(const char*)>& given,
                 int fallback) {
  const int threads = given("--threads") ? parse_int_option("--threads", args.threads) : fallback;
  if (threads < 1) throw UsageError("--threads: must be >= 1, got " + std::to_string(threads));
  return threads;
}

// --baseline, which must name one of the sweep's algorithms.
std::string checked_baseline(const SweepArgs& args, const tasks::SweepPlan& plan) {
  if (args.baseline.empty()) return args.baseline;
  if (std::find(plan.algos.begin(), plan.algos.end(), args.baseline) == plan.algos.end()) {
    throw UsageError("--baseline: '" + excerpt(args.baseline) + "' is not one of --algos");
  }
  return args.baseline;
}

tasks::SweepOptions sweep_options(const SweepArgs& args, const tasks::SweepPlan& plan,
                                  Progress& progress, int threads) {
  tasks::SweepOptions options;
  options.out = args.out;
  options.resume = args.resume;
  options.threads = threads;
  options.baseline = checked_baseline(args, plan);
  options.on_progress = [&plan, &progress](const tasks::SweepProgress& p) {
    progress.update(
        p.done, p.total, [&] { return progress_line(plan, p); }, p.done - p.done_this_run,
        p.done == p.total);
  };
  return options;
}

tasks::TrialFn trial_fn(const tasks::SweepPlan& plan,
                        const std::vector<tasks::TrainConfig>& configs) {
  return [&plan, &configs](const tasks::TrialTask& t) {
    return cartpole_trial(configs[t.algo_index], t, plan.max_epochs);
  };
}

#ifdef CAC_WITH_MPI
// `cac sweep` under mpirun or srun: rank 0 plans, owns DIR and reports; the other ranks get
// the plan from it and only run trials. --threads counts per rank and defaults to 1 (the usual
// layout is one rank per core). A plan error on rank 0 is broadcast as an empty plan, so the
// other ranks stop quietly and mpirun exits with rank 0's code.
void run_mpi_sweep(const SweepArgs& args, const std::function<bool(const char*)>& given) {
  tasks::mpi::Job job;
  const int threads = thread_count(args, given, 1);
  tasks::SweepPlan plan;
  double record_interval = kDefaultProgressIntervalS;  // rank 0's: the others print nothing
  if (job.rank() == 0) {
    try {
      record_interval = progress_interval(args.progress_interval);
      plan = configured_plan(args, given);
      checked_baseline(args, plan);
    } catch (...) {
      job.broadcast("");
      throw;
    }
  }
  const std::string text = job.broadcast(tasks::plan_to_json(plan).dump());
  if (text.empty()) return;
  plan = tasks::plan_from_json(nlohmann::json::parse(text));
  const std::vector<tasks::TrainConfig> configs = stored_configs(plan);
  const tasks::TrialFn trial = trial_fn(plan, configs);
  if (job.rank() != 0) {
    tasks::mpi::serve_trials(job, plan, threads, trial);
    // Stopped by SIGINT/SIGTERM: exit as rank 0 does (128 + the signal), so that the job's exit
    // code says so whichever rank the launcher reports; rank 0 alone prints the line.
    if (const int sig = interrupt_signal(); sig != 0) exit_code() = Interrupted(sig).exit_code();
    return;
  }
  Progress progress({args.quiet, record_interval, "cac sweep", "trials"});
  const tasks::SweepRun run = tasks::mpi::coordinate(
      job, plan, sweep_options(args, plan, progress, threads), threads, trial);
  progress.finish();
  // MPI_Finalize waits for the launcher (some 45 ms with Open MPI 4.1, a fence over its
  // socket); the reports need no MPI, so they are written meanwhile, on a thread of their own.
  auto reports = std::async(std::launch::async, [&] {
    report_sweep(plan, run, args.out,
                 std::to_string(job.size()) + " ranks x " + threads_text(threads));
    if (args.stats) std::cerr << tasks::costs_text(run, job.size() > 1) << "\n";
  });
  job.finalize();
  reports.get();
}
#endif

void run_sweep_command(const SweepArgs& args, const std::function<bool(const char*)>& given) {
#ifdef CAC_WITH_MPI
  if (tasks::mpi::launched_by_mpi()) {
    run_mpi_sweep(args, given);
    return;
  }
#endif
  const double record_interval = progress_interval(args.progress_interval);
  const tasks::SweepPlan plan = configured_plan(args, given);
  checked_baseline(args, plan);
  const int threads = thread_count(
      args, given, static_cast<int>(std::max(1U, std::thread::hardware_concurrency())));
  const std::vector<tasks::TrainConfig> configs = stored_configs(plan);
  Progress progress({args.quiet, record_interval, "cac sweep", "trials"});
  const tasks::SweepRun run =
      tasks::run_sweep(plan, sweep_options(args, plan, progress, threads), trial_fn(plan, configs));
  progress.finish();
  report_sweep(plan, run, args.out, threads_text(threads));
  if (args.stats) std::cerr << tasks::costs_text(run, false) << "\n";
}

void setup_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "Figure 2 reproduction: trials of algorithms x time steps, parallel, resumable");
  cmd->footer(
      "Writes DIR/sweep.json (the full configuration), DIR/trials.csv (one row per finished "
      "trial), DIR/summary.csv and DIR/summary.md (per algo and dt: successes with a Wilson "
      "interval, median and p90 epochs and seconds to success over all trials with bootstrap "
      "intervals; and over successful trials only), DIR/comparison.csv (per dt, median ratio "
      "and Fisher test against --baseline) and DIR/fig2.png. Trial seeds derive "
      "from --seed, algo, dt and trial index only, so results do not depend on --threads. An "
      "existing sweep in DIR is continued with --resume (flags left out come from its "
      "sweep.json; --trials may grow) and refused without it. See "
      "docs/sweep.md.");
  auto args = std::make_shared<SweepArgs>();
  cmd->add_option("--algos", args->algos,
                  "Comma-separated learner presets: names (`cac presets` lists them) or preset "
                  "files NAME.json")
      ->capture_default_str();
  describe_on_help(cmd->add_option("--task", args->task), "Task", [] {
    return "Task: " + task_choices() + " (default: the algorithms' own, " +
           std::string(tasks::kDefaultTask) +
           " unless an old alias names another), applied after each algorithm's preset and "
           "before --set";
  });
  cmd->add_option("--tuned-for", args->tuned_for,
                  "Use each preset's values tuned for this task (default: --task's own)");
  describe_on_help(cmd->add_option("--dts", args->dts),
                   "Comma-separated time steps [s] (default: the task's)", [] {
                     return "Comma-separated time steps [s] (default: the task's; " +
                            per_task([](const tasks::TaskDef& t) {
                              std::string dts;
                              for (const double dt : t.default_dts) {
                                // Two appends: GCC 12 flags `"" + string&&` (-Wrestrict).
                                if (!dts.empty()) dts += ',';
                                dts += format_double(dt);
                              }
                              return dts;
                            }) +
                            ")";
                   });
  cmd->add_option("--trials", args->trials, "Trials per algorithm and time step")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Root seed of every trial seed")->capture_default_str();
  cmd->add_option("--max-epochs", args->max_epochs, "Epochs before a trial counts as stuck")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (default: hardware concurrency)");
  cmd->add_option("--out", args->out, "Output directory DIR (created if missing)")
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume,
                "Continue the sweep in DIR, skipping finished trials; flags left out are taken "
                "from DIR/sweep.json");
  cmd->add_option("--set", args->sets,
                  "KEY=VALUE applied to every algorithm after its preset (repeatable)");
  cmd->add_flag("--quiet", args->quiet, "No progress line or records on stderr");
  add_progress_interval_option(cmd, args->progress_interval);
  cmd->add_flag("--stats", args->stats,
                "At the end, print on stderr what coordinating the sweep cost per trial (rank 0 "
                "under MPI: recording, messages, the other ranks' waits for work)");
  cmd->add_option("--baseline", args->baseline,
                  "Reference algorithm of the comparisons in summary.md and comparison.csv "
                  "(default: the first of --algos)");
  cmd->callback([args, cmd]() {
    run_sweep_command(*args, [cmd](const char* flag) { return cmd->count(flag) > 0; });
  });
}

}  // namespace

CAC_REGISTER_COMMAND("sweep", 40, setup_sweep)

}  // namespace cac::app
