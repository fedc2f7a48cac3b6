// Steps per second of each cart-pole engine and mode, side by side (items_per_second), what a
// Bullet world costs to build and hold, and many held at once. Steps go through the
// CartPoleEngine interface, as the tasks' hot loop calls them.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <memory>
#include <vector>

#include "cac/sim/analytic_cartpole.h"
#include "cac/sim/bullet_cartpole.h"
#include "cac/sim/cartpole_engine.h"

namespace {

using cac::sim::AccelerationMethod;
using cac::sim::AnalyticCartPole;
using cac::sim::BulletBody;
using cac::sim::BulletCartPole;
using cac::sim::BulletOptions;
using cac::sim::CartPoleEngine;
using cac::sim::CartPoleParams;
using cac::sim::Engine;
using cac::sim::Integrator;

constexpr double kStep = 0.01;        // [s], the paper's control step
constexpr double kInput = 10.0;       // [N] or [m/s^2], bang-bang, sign alternating
constexpr long kStepsPerReset = 500;  // an episode-like length: keeps the pole's motion bounded

void run(benchmark::State& state, CartPoleEngine& engine, bool acceleration) {
  engine.reset({0.0, 0.0, 0.05, 0.0});
  long n = 0;
  for (auto _ : state) {
    const double u = (n & 1) != 0 ? kInput : -kInput;
    if (acceleration) {
      engine.step_acceleration(u, kStep);
    } else {
      engine.step_force(u, kStep);
    }
    if (++n % kStepsPerReset == 0) engine.reset({0.0, 0.0, 0.05, 0.0});
    benchmark::DoNotOptimize(engine.state());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_BulletForce(benchmark::State& state) {
  BulletCartPole e{CartPoleParams{}};
  run(state, e, false);
}
void BM_BulletForceWorldStep(benchmark::State& state) {
  BulletOptions o;
  o.world_step = true;
  BulletCartPole e(CartPoleParams{}, o);
  run(state, e, false);
}
void BM_BulletForceRK4(benchmark::State& state) {
  BulletOptions o;
  o.rk4 = true;
  BulletCartPole e(CartPoleParams{}, o);
  run(state, e, false);
}
void BM_BulletAccelInverseDynamics(benchmark::State& state) {
  BulletCartPole e{CartPoleParams{}};
  run(state, e, true);
}
void BM_BulletAccelJointMotor(benchmark::State& state) {
  BulletOptions o;
  o.acceleration = AccelerationMethod::JointMotor;
  BulletCartPole e(CartPoleParams{}, o);
  run(state, e, true);
}
void BM_AnalyticForce(benchmark::State& state, Integrator integrator) {
  AnalyticCartPole e(CartPoleParams{}, integrator);
  run(state, e, false);
}
void BM_AnalyticAccelSemiImplicit(benchmark::State& state) {
  AnalyticCartPole e(CartPoleParams{}, Integrator::SemiImplicitEuler);
  run(state, e, true);
}
void BM_BulletReset(benchmark::State& state) {
  BulletCartPole e{CartPoleParams{}};
  for (auto _ : state) e.reset({0.0, 0.0, 0.05, 0.0});
  state.SetItemsProcessed(state.iterations());
}

// n cart-poles stepped in turn, each on its own multibody (body 0) or all on this thread's
// (1: CompactBulletCartPole, as the vector env steps them): what holding n of them costs a
// step, once they no longer fit the cache. Counter bytes_per_engine: the heap each holds
// (mallinfo2's in-use bytes; meaningful at large n, where freed blocks no longer cover it).
void BM_BulletForceMany(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(1));
  const auto body = state.range(0) != 0 ? BulletBody::PerThread : BulletBody::Own;
  std::vector<std::unique_ptr<CartPoleEngine>> engines;
  const std::size_t before = mallinfo2().uordblks;
  for (std::size_t i = 0; i < n; ++i) {
    engines.push_back(make_engine(Engine::Bullet, Integrator::SemiImplicitEuler, {}, body));
  }
  state.counters["bytes_per_engine"] =
      static_cast<double>(mallinfo2().uordblks - before) / static_cast<double>(n);
  const auto reset_all = [&engines] {
    for (auto& e : engines) e->reset({0.0, 0.0, 0.05, 0.0});
  };
  reset_all();
  std::size_t k = 0;
  long steps = 0;
  for (auto _ : state) {
    CartPoleEngine& e = *engines[k];
    e.step_force((steps / static_cast<long>(n) & 1) != 0 ? kInput : -kInput, kStep);
    benchmark::DoNotOptimize(e.state());
    if (++k == n) k = 0;
    if (++steps % (kStepsPerReset * static_cast<long>(n)) == 0) reset_all();
  }
  state.SetItemsProcessed(state.iterations());
}

// Building and destroying one world: the direct path (the default) and through the dynamics
// world (world_step; RK4 and the joint motor build the same). Counter bytes_per_world: the heap
// a held world occupies (mallinfo2's in-use bytes over 256 worlds held at once, per world).
void BM_BulletBuild(benchmark::State& state) {
  BulletOptions o;
  o.world_step = state.range(0) != 0;
  for (auto _ : state) {
    BulletCartPole e(CartPoleParams{}, o);
    benchmark::DoNotOptimize(e.state());
  }
  constexpr int kHeld = 256;
  std::vector<std::unique_ptr<BulletCartPole>> held;
  held.reserve(kHeld);
  const std::size_t before = mallinfo2().uordblks;
  for (int i = 0; i < kHeld; ++i)
    held.push_back(std::make_unique<BulletCartPole>(CartPoleParams{}, o));
  const std::size_t after = mallinfo2().uordblks;
  state.counters["bytes_per_world"] = static_cast<double>(after - before) / kHeld;
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_BulletForce);
BENCHMARK(BM_BulletForceWorldStep);
BENCHMARK(BM_BulletForceRK4);
BENCHMARK(BM_BulletAccelInverseDynamics);
BENCHMARK(BM_BulletAccelJointMotor);
BENCHMARK_CAPTURE(BM_AnalyticForce, SemiImplicit, Integrator::SemiImplicitEuler);
BENCHMARK_CAPTURE(BM_AnalyticForce, ExplicitEuler, Integrator::ExplicitEuler);
BENCHMARK_CAPTURE(BM_AnalyticForce, RK4, Integrator::RK4);
BENCHMARK(BM_AnalyticAccelSemiImplicit);
BENCHMARK(BM_BulletReset);
BENCHMARK(BM_BulletBuild)->ArgName("world")->Arg(0)->Arg(1);
BENCHMARK(BM_BulletForceMany)
    ->ArgNames({"per_thread", "n"})
    ->ArgsProduct({{0, 1}, {1, 64, 1024, 4096}});

}  // namespace

BENCHMARK_MAIN();
