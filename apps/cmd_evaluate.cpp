// `cac evaluate --policy P --episodes N [--seed S]`: a saved cart-pole policy judged over N
// episodes of its task's protocol with exploration off and no learning, as one JSON line (the
// keys of `python3 -m cac evaluate`, docs/python.md).
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/base/error.h"
#include "cac/base/interrupt.h"
#include "cac/base/rng.h"
#include "cac/core/agent.h"
#include "cac/tasks/cartpole/policy_rollout.h"
#include "cac/tasks/presets/policy_task.h"
#include "cac/tasks/sweep/sweep_stats.h"

namespace cac::app {
namespace {

struct EvaluateArgs {
  std::string policy;
  std::string config;  // the training config.json (default: the one beside the policy)
  std::string task;    // default: the config's task_preset, else paper2014
  std::string episodes = "100";
  std::string seed = "1";
};

// The bootstrap's stream, apart from the episodes' starts (epoch_seed(seed, k)).
constexpr std::uint64_t kEvaluationBootstrapTag = 0x4556414C424F4F54ULL;  // "EVALBOOT"

void run_evaluate(const EvaluateArgs& a) {
  const long long episodes = parse_int_option("--episodes", a.episodes);
  if (episodes > tasks::kMaxEvaluationEpisodes) {
    throw UsageError("--episodes: must be in 1.." + std::to_string(tasks::kMaxEvaluationEpisodes) +
                     ", got " + std::to_string(episodes));
  }
  const std::uint64_t seed = parse_seed("--seed", a.seed);
  LoadedPolicy loaded = load_policy({a.policy, a.config, a.task});
  const std::unique_ptr<core::Agent>& agent = loaded.agent;
  const tasks::PolicyTask& pt = loaded.task;
  install_interrupt_handlers();
  const tasks::PolicyEvaluation ev = tasks::evaluate_policy(
      *agent, pt.task, pt.dt, static_cast<int>(episodes), seed, [] { throw_if_interrupted(); });
  const tasks::Bootstrap mean =
      tasks::bootstrap_mean(ev.returns, derive_seed(seed, {kEvaluationBootstrapTag}));
  double var = 0.0;
  for (double r : ev.returns) var += (r - mean.value) * (r - mean.value);
  var /= static_cast<double>(ev.returns.size());  // population variance, as numpy's std
  double length = 0.0;
  for (long long n : ev.lengths) length += static_cast<double>(n);
  length /= static_cast<double>(ev.lengths.size());
  const nlohmann::ordered_json line = {
      {"env", pt.name},
      {"episodes", episodes},
      {"seed", seed},
      {"mean_return", mean.value},
      {"std_return", std::sqrt(var)},
      {"ci95_return", {mean.interval.lo, mean.interval.hi}},
      {"mean_length", length},
  };
  std::cout << line.dump() << "\n";
}

void setup_evaluate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "evaluate", "Judge a saved cart-pole policy over N episodes, exploration off, no learning");
  cmd->footer(
      "Loads policy.json (from cac train), finds its task as cac render --policy does (--task, "
      "else the config.json beside the policy or --config, else paper2014; dt from that config, "
      "else the policy's own), and runs --episodes episodes of the task's protocol: each ends "
      "at the task's success time, a failure or the track's end, from the start state the "
      "episode's seed draws (episode k from --seed and k). The actor emits its mean output "
      "(no exploration noise) and does not learn. Prints one JSON line: env (the task), "
      "episodes, seed, mean_return, std_return (population), ci95_return ([low, high], "
      "percentile bootstrap of the mean over the episodes, 10000 resamples seeded from --seed), "
      "mean_length (control steps). The same --seed gives the same line.");
  auto args = std::make_shared<EvaluateArgs>();
  cmd->add_option("--policy", args->policy, "Trained agent (policy.json)")
      ->type_name("FILE")
      ->required();
  cmd->add_option("--episodes", args->episodes, "Episodes to run (1..100000)")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the episodes' start states and the bootstrap")
      ->capture_default_str();
  cmd->add_option("--config", args->config,
                  "Training config.json whose task and dt to use (default: the one beside "
                  "--policy, if any)")
      ->type_name("FILE");
  cmd->add_option("--task", args->task,
                  "Task preset (default: the config's task_preset, else paper2014)");
  cmd->callback([args]() { run_evaluate(*args); });
}

}  // namespace

CAC_REGISTER_COMMAND("evaluate", 65, setup_evaluate)

}  // namespace cac::app
