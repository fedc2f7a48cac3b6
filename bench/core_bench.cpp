// Time per learner step: the default cart-pole agents (2 inputs, CAC and PG) and the two-cue
// cascade critic (4 inputs, 7 units). Run in Release; reported in docs/learner.md.
#include <array>
#include <cstdint>

#include <benchmark/benchmark.h>

#include "cac/base/params.h"
#include "cac/core/agent.h"
#include "cac/core/algos/cac.h"
#include "cac/core/critics/cascade_critic.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/presets/run_resolver.h"

namespace {

constexpr double kCartPoleDt = 0.01;  // [s] the prototype's control period
constexpr std::uint64_t kSeed = 1;

void run_agent(benchmark::State& state, const char* setting) {
  // Core's defaults with the cart-pole critic (its defaults are a task preset) in core's
  // default activation: the learner this benchmark has always timed.
  cac::core::AgentConfig cfg;
  cfg.algo.as<cac::core::CacParams>().critic =
      cac::tasks::preset("cac").agent.algo.as<cac::core::CacParams>().critic;
  cac::apply_setting(cfg, "critic.activation=rational-tanh");
  cac::apply_setting(cfg, setting);
  auto agent = cac::core::make_agent(cfg, kCartPoleDt, 2, 1, kSeed);
  agent->begin_episode();
  std::array<double, 2> obs{0.1, -0.2};
  std::array<double, 1> action{};
  double reward = 0.0;
  for (auto _ : state) {
    agent->act(obs, reward, action);
    obs[0] = 0.9 * obs[0] + 0.05 * action[0];  // keep inputs moving without a simulator
    obs[1] = -0.5 * obs[1] + 0.01;
    benchmark::DoNotOptimize(action);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CacAgentStep(benchmark::State& state) { run_agent(state, "algo=cac"); }
void BM_CacAgentStepLinearCritic(benchmark::State& state) {
  run_agent(state, "critic_kind=linear");
}
void BM_PgAgentStep(benchmark::State& state) { run_agent(state, "algo=pg"); }

void BM_TwoCueCriticStep(benchmark::State& state) {
  const cac::core::CascadeCriticParams params;  // reference two-cue values: 4 inputs, H = 7
  cac::Rng rng(kSeed);
  cac::core::CascadeCritic critic(params, cac::core::CriticSetup{4, 0.98, 0.0}, rng);
  constexpr int kTrialSteps = 140;  // 40-step trial + 100-step gap (spec §6)
  std::array<double, 4> x{};
  int t = 0;
  for (auto _ : state) {
    if (t++ % kTrialSteps == 0) x = {1.0, 1.0, 1.0, 1.0};  // restart: no subnormal inputs
    benchmark::DoNotOptimize(critic.step(x, 0.0));
    for (double& v : x) v *= 0.98;  // the decaying cue channels of spec §6
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_CacAgentStep);
BENCHMARK(BM_CacAgentStepLinearCritic);
BENCHMARK(BM_PgAgentStep);
BENCHMARK(BM_TwoCueCriticStep);

}  // namespace

BENCHMARK_MAIN();
