// Shared by the sweep's tests: a fake trial (a pure function of its seed), a small plan, a
// trials.csv comparison without wall times, and a temporary-directory fixture.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>

#include "cac/base/rng.h"
#include "cac/tasks/sweep/sweep.h"

namespace cac::tasks::sweep_test_support {

namespace fs = std::filesystem;

// A stand-in for the cart-pole trial: its outcome is a pure function of the seed, and it
// sleeps a seed-dependent time so that, with several threads, trials finish out of order.
inline TrialRecord fake_trial(const TrialTask& task) {
  constexpr double kSuccessProbability = 0.7;
  constexpr double kDivergedProbability = 0.1;
  constexpr int kMaxFakeEpochs = 60;
  constexpr int kMaxSleepUs = 3000;
  constexpr long long kStepsPerEpoch = 100;
  Rng rng(task.seed);
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::microseconds(rng.next_u64() % kMaxSleepUs));
  TrialRecord o;
  o.epochs = 1 + static_cast<int>(rng.next_u64() % kMaxFakeEpochs);
  const double u = rng.uniform();
  o.outcome = u < kSuccessProbability          ? TrialOutcome::Success
              : u > 1.0 - kDivergedProbability ? TrialOutcome::Diverged
                                               : TrialOutcome::Stuck;
  if (o.success()) o.epochs_to_success = o.epochs;
  o.steps = o.epochs * kStepsPerEpoch;
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

inline SweepPlan small_plan() {
  SweepPlan p;
  p.algos = {"cac", "pg"};
  p.dts = {0.02, 0.01, 0.005};
  p.trials = 4;
  p.seed = 7;
  p.max_epochs = 60;
  p.sets = {"agent.actor.noise_std=0.05"};
  p.configs = {{"cac", {{"x", 1}}}, {"pg", {{"x", 2}}}};
  p.version = "test";
  return p;
}

// trials.csv without its wall_s column (the 9th), the only one allowed to differ between runs.
inline std::string without_wall(const std::string& csv) {
  constexpr int kWallColumn = 8;  // 0-based
  std::istringstream in(csv);
  std::string line;
  std::string out;
  while (std::getline(in, line)) {
    std::size_t start = 0;
    for (int i = 0; i < kWallColumn; ++i) start = line.find(',', start) + 1;
    const std::size_t end = line.find(',', start);
    out += line.substr(0, start) + line.substr(end) + "\n";
  }
  return out;
}

// A fresh temporary directory per test, removed afterwards.
class SweepDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() /
            ("cac_sweep_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path dir(const std::string& name) const { return root_ / name; }
  fs::path root_;
};

inline SweepOptions opts(const fs::path& out, int threads, bool resume = false) {
  SweepOptions o;
  o.out = out;
  o.threads = threads;
  o.resume = resume;
  return o;
}

}  // namespace cac::tasks::sweep_test_support
