// Throughput of cart-pole training in control steps per second: the task alone (Bullet and
// analytic physics), the learner alone, and both together as `cac train` runs them; and what a
// one-epoch trial costs (the tiny trials of bench/sweep_scaling.sh).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "cac/core/agent.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/presets/run_resolver.h"

namespace {

constexpr double kDt = 0.01;
// A hand-tuned PD law that keeps the pole up, so task-only epochs are long and reset costs are
// not what is measured. Gains in scaled observation units (spec §5 scaling).
constexpr double kPdAngleGain = 3.0;
constexpr double kPdRateGain = 1.0;

using cac::tasks::CartPoleTask;
using cac::tasks::StepResult;

void task_only(benchmark::State& state, cac::sim::Engine engine) {
  cac::tasks::CartPoleTaskParams p;
  p.engine = engine;
  CartPoleTask task(p, kDt);
  std::uint64_t epoch = 0;
  std::span<const double> obs = task.reset(epoch);
  std::array<double, 1> a{};
  for (auto _ : state) {
    a[0] = kPdAngleGain * obs[0] + kPdRateGain * obs[1];
    const StepResult r = task.step(a);
    obs = (r.terminated || r.truncated) ? task.reset(++epoch) : r.observation;
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_TaskBullet(benchmark::State& state) { task_only(state, cac::sim::Engine::Bullet); }
void BM_TaskAnalytic(benchmark::State& state) { task_only(state, cac::sim::Engine::Analytic); }

// The learner alone on a fixed observation stream (no epoch ends).
void BM_Agent(benchmark::State& state, const std::string& algo) {
  const auto cfg = cac::tasks::preset(algo);
  auto agent = cac::core::make_agent(cfg.agent, kDt, 2, 1, 1);
  agent->begin_episode();
  std::array<double, 2> obs{0.01, -0.02};
  std::array<double, 1> a{};
  for (auto _ : state) {
    agent->act(obs, 0.0, a);
    obs[0] = -0.5 * obs[0] + 0.01 * a[0];  // keep the inputs moving and bounded
    benchmark::DoNotOptimize(a.data());
  }
  state.SetItemsProcessed(state.iterations());
}

// Task + learner as in a trial: one run_epoch per benchmark iteration; items are steps.
void BM_Train(benchmark::State& state, const std::string& algo, cac::sim::Engine engine) {
  auto cfg = cac::tasks::preset(algo);
  cfg.task.engine = engine;
  CartPoleTask task(cfg.task, kDt);
  auto agent = cac::core::make_agent(cfg.agent, kDt, task.observation_dim(), 1, 1);
  long long steps = 0;
  int epoch = 0;
  for (auto _ : state) {
    ++epoch;
    steps += cac::tasks::run_epoch(*agent, task, cac::tasks::epoch_seed(1, epoch), epoch).steps;
  }
  state.SetItemsProcessed(steps);
}

// One whole trial capped at one epoch (dt 0.04, as bench/sweep_scaling.sh's): building the task
// (its Bullet world) and the agent, the epoch, the teardown. Counter bytes_per_trial: the heap a
// trial's task and agent occupy while it runs (mallinfo2's in-use bytes).
void BM_OneEpochTrial(benchmark::State& state, const std::string& algo) {
  constexpr double kTinyDt = 0.04;
  const auto cfg = cac::tasks::preset(algo);
  std::uint64_t seed = 0;
  long long steps = 0;
  for (auto _ : state) {
    const auto r = cac::tasks::run_trial(cfg, kTinyDt, ++seed, 1);
    steps += r.steps;
    benchmark::DoNotOptimize(r.epochs);
  }
  // Held many at once: glibc's per-thread cache of freed blocks (counted as in use) would
  // hide the first few.
  constexpr int kHeld = 64;
  std::vector<std::pair<std::unique_ptr<CartPoleTask>, std::unique_ptr<cac::core::Agent>>> held;
  held.reserve(kHeld);
  const std::size_t before = mallinfo2().uordblks;
  for (int i = 0; i < kHeld; ++i) {
    auto task = std::make_unique<CartPoleTask>(cfg.task, kTinyDt);
    auto agent = cac::core::make_agent(cfg.agent, kTinyDt, task->observation_dim(), 1, 1);
    held.emplace_back(std::move(task), std::move(agent));
  }
  state.counters["bytes_per_trial"] = static_cast<double>(mallinfo2().uordblks - before) / kHeld;
  state.counters["steps_per_trial"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_TaskBullet);
BENCHMARK(BM_TaskAnalytic);
BENCHMARK_CAPTURE(BM_Agent, cac, std::string("cac"));
BENCHMARK_CAPTURE(BM_Agent, pg, std::string("pg"));
BENCHMARK_CAPTURE(BM_Train, cac_bullet, std::string("cac"), cac::sim::Engine::Bullet);
BENCHMARK_CAPTURE(BM_Train, pg_bullet, std::string("pg"), cac::sim::Engine::Bullet);
BENCHMARK_CAPTURE(BM_Train, cac_analytic, std::string("cac"), cac::sim::Engine::Analytic);
BENCHMARK_CAPTURE(BM_OneEpochTrial, pg, std::string("pg"));
BENCHMARK_CAPTURE(BM_OneEpochTrial, cac_rbf_ct, std::string("cac-rbf-ct"));

}  // namespace

BENCHMARK_MAIN();
