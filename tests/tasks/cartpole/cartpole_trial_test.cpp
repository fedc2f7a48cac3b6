// Tests of the trial protocol: third consecutive success ends the trial, epochs are counted
// including the successful ones, rejection after max_epochs, determinism by seed, divergence
// reporting, and that a policy learned by `cac train` balances for 10 s without noise.
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/presets/run_resolver.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "../config_value.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/agent.h"

namespace cac::tasks {
namespace {

constexpr double kDt = 0.01;

// A non-learning agent whose epochs succeed or fail on cue: on a "good" epoch it balances the
// pole with a PD law, otherwise it pushes the cart flat out (the pole falls within a second).
// Optionally emits NaN at a given epoch and step, to exercise divergence reporting.
class ScriptedAgent final : public core::Agent {
 public:
  explicit ScriptedAgent(std::function<bool(int)> good, int nan_epoch = 0, long long nan_step = 0)
      : good_(std::move(good)), nan_epoch_(nan_epoch), nan_step_(nan_step) {}
  std::string_view algo() const override { return "scripted"; }
  void begin_episode() override {
    ++epoch_;
    step_ = 0;
  }
  void act(std::span<const double> obs, double /*reward*/, std::span<double> action) override {
    ++step_;
    // PD in scaled units: a = 10 * (0.6 theta/0.3 + 0.45 theta_dot/1.5) = 20 theta + 3 theta_dot.
    constexpr double kAngle = 0.6;
    constexpr double kRate = 0.45;
    action[0] = good_(epoch_) ? kAngle * obs[0] + kRate * obs[1] : 1.0;
    if (epoch_ == nan_epoch_ && step_ == nan_step_) action[0] = std::nan("");
  }
  void end_episode(std::span<const double>, double, core::EpisodeEnd) override {}
  double value() const override { return value_; }
  double intrinsic_reward() const override { return 0.0; }
  void set_exploration(bool) override {}
  void set_value(double v) { value_ = v; }
  int observation_dim() const override { return 2; }
  int action_dim() const override { return 1; }
  bool finite() const override { return true; }
  nlohmann::json to_json() const override { return nlohmann::json::object(); }
  void restore_state(const nlohmann::json&) override {}

 private:
  std::function<bool(int)> good_;
  int nan_epoch_;
  long long nan_step_;
  int epoch_ = 0;
  long long step_ = 0;
  double value_ = 0.0;
};

TrialResult scripted_trial(std::function<bool(int)> good, int max_epochs, int nan_epoch = 0,
                           long long nan_step = 0) {
  CartPoleTask task(CartPoleTaskParams{}, kDt);
  return run_trial_with(std::make_unique<ScriptedAgent>(std::move(good), nan_epoch, nan_step), task,
                        1, max_epochs);
}

// The protocol's invariants, whatever the learner did.
void expect_consistent(const TrialResult& t, int max_epochs) {
  ASSERT_EQ(static_cast<int>(t.log.size()), t.epochs);
  long long steps = 0;
  int streak = 0;
  for (std::size_t i = 0; i < t.log.size(); ++i) {
    const EpochRecord& e = t.log[i];
    EXPECT_EQ(e.epoch, static_cast<int>(i) + 1);
    EXPECT_DOUBLE_EQ(e.balanced_s, e.steps * kDt);
    EXPECT_EQ(e.success, e.steps == success_steps_for(10.0, kDt)) << "epoch " << e.epoch;
    // On the paper's task an epoch that did not fail timed out, which is a success.
    EXPECT_EQ(e.failure == EpochFailure::None, e.success) << "epoch " << e.epoch;
    steps += e.steps;
    streak = e.success ? streak + 1 : 0;
    if (i + 1 < t.log.size()) {
      EXPECT_LT(streak, kSuccessesToWin) << "the trial ran on after a win, epoch " << e.epoch;
    }
  }
  EXPECT_EQ(steps, t.steps);
  if (t.success()) {
    ASSERT_TRUE(t.epochs_to_success.has_value());
    EXPECT_EQ(*t.epochs_to_success, t.epochs);  // counts the three successful epochs too
    EXPECT_EQ(streak, kSuccessesToWin);
  } else {
    EXPECT_FALSE(t.epochs_to_success.has_value());
    EXPECT_EQ(t.epochs, max_epochs);
  }
  ASSERT_NE(t.agent, nullptr);
  EXPECT_TRUE(t.agent->finite());
}

TEST(CartPoleTrial, ThreeSuccessesFromTheStartTakeThreeEpochs) {
  const TrialResult t = scripted_trial([](int) { return true; }, 100);
  expect_consistent(t, 100);
  EXPECT_TRUE(t.success());
  EXPECT_EQ(t.epochs_to_success, 3);
  EXPECT_EQ(t.steps, 3 * success_steps_for(10.0, kDt));
}

TEST(CartPoleTrial, OnlyConsecutiveSuccessesCount) {
  // S S F S S F F S S S -> the trial ends at epoch 10, counting every epoch.
  const std::vector<bool> pattern{true, true, false, true, true, false, false, true, true, true};
  const TrialResult t = scripted_trial([&](int e) { return pattern.at(e - 1); }, 100);
  expect_consistent(t, 100);
  EXPECT_TRUE(t.success());
  EXPECT_EQ(t.epochs_to_success, 10);
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    EXPECT_EQ(t.log[i].success, pattern[i]);
    // Pushed flat out, the pole falls within a second, long before the cart runs 2.4 m.
    EXPECT_EQ(t.log[i].failure, pattern[i] ? EpochFailure::None : EpochFailure::Angle);
  }
}

TEST(CartPoleTrial, RejectedAfterMaxEpochsWithoutAStreak) {
  const TrialResult t = scripted_trial([](int e) { return e % 3 != 0; }, 20);
  expect_consistent(t, 20);
  EXPECT_FALSE(t.success());
  EXPECT_EQ(t.epochs, 20);
}

TEST(CartPoleTrial, OutcomeIsSuccessOrStuck) {
  EXPECT_EQ(scripted_trial([](int) { return true; }, 10).outcome, TrialOutcome::Success);
  EXPECT_EQ(scripted_trial([](int) { return false; }, 4).outcome, TrialOutcome::Stuck);
}

// The observer sees every step in order, the state the observation was made of, the action the
// task then applies, and the end once; watching changes nothing in the epoch.
TEST(RunEpoch, ObserverSeesEveryStepThenTheEnd) {
  CartPoleTaskParams p;
  p.obs_noise_std = 0.0;  // the observation is then the scaled state
  p.success_s = 0.5;
  CartPoleTask task(p, kDt);
  ScriptedAgent agent([](int e) { return e == 1; });
  std::vector<EpochStep> seen;
  std::vector<double> actions;
  const EpochRecord watched = run_epoch(agent, task, 42, 1, [&](const EpochStep& s) {
    seen.push_back(s);
    actions.push_back(s.action.empty() ? 0.0 : s.action[0]);
    EXPECT_EQ(s.observation.size(), 2U);
    EXPECT_DOUBLE_EQ(s.observation[0], s.state.theta / p.theta_scale);
    EXPECT_DOUBLE_EQ(s.observation[1], s.state.theta_dot / p.theta_dot_scale);
  });
  ASSERT_EQ(static_cast<long long>(seen.size()), watched.steps + 1);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].step, static_cast<long long>(k));
    EXPECT_EQ(seen[k].end, k + 1 == seen.size());
    EXPECT_EQ(seen[k].action.size(), seen[k].end ? 0U : 1U);
  }
  EXPECT_EQ(seen.front().reward, 0.0);  // nothing has happened before the first step
  EXPECT_EQ(seen.front().state.theta, task.start_state().theta);
  EXPECT_EQ(seen.back().state.x, task.state().x);  // the end shows the final state

  // Replaying the observed actions open-loop on a fresh task reproduces the observed states.
  CartPoleTask replay(p, kDt);
  replay.reset(42);
  for (std::size_t k = 0; k + 1 < seen.size(); ++k) {
    EXPECT_EQ(replay.state().theta, seen[k].state.theta) << "step " << k;
    replay.step(std::array<double, 1>{actions[k]});
  }
  CartPoleTask plain(p, kDt);
  ScriptedAgent same([](int e) { return e == 1; });
  const EpochRecord unwatched = run_epoch(same, plain, 42, 1);
  EXPECT_EQ(unwatched.steps, watched.steps);
  EXPECT_EQ(unwatched.success, watched.success);
}

TEST(CartPoleTrial, NonFiniteActionNamesEpochAndStep) {
  try {
    scripted_trial([](int) { return true; }, 10, 2, 7);
    FAIL() << "expected a RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("epoch 2, step 7"), std::string::npos) << e.what();
  }
}

TEST(CartPoleTrial, RunawayValueEstimateIsADivergence) {
  auto agent = std::make_unique<ScriptedAgent>([](int) { return true; });
  agent->set_value(1e12);  // a critic far beyond any possible return of rewards in [-1, 0]
  CartPoleTask task(CartPoleTaskParams{}, kDt);
  try {
    run_trial_with(std::move(agent), task, 1, 10);
    FAIL() << "expected a RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("epoch 1, step 1: value estimate"), std::string::npos)
        << e.what();
  }
}

TEST(CartPoleTrial, EndsAtTheThirdConsecutiveSuccess) {
  const TrialResult t = run_trial(preset("cac"), kDt, 1, 2000);
  ASSERT_TRUE(t.success()) << "the default CAC should solve seed 1 quickly";
  expect_consistent(t, 2000);
  EXPECT_GE(t.epochs, kSuccessesToWin);
  for (int k = 1; k <= kSuccessesToWin; ++k) EXPECT_TRUE(t.log[t.log.size() - k].success);
}

TEST(CartPoleTrial, IsRejectedAfterMaxEpochs) {
  const TrialResult t = run_trial(preset("cac"), kDt, 1, 1);
  expect_consistent(t, 1);
  EXPECT_FALSE(t.success());
  EXPECT_EQ(t.epochs, 1);
}

TEST(CartPoleTrial, SameSeedSameTrial) {
  for (const char* algo : {"cac", "pg"}) {
    const TrialResult a = run_trial(preset(algo), kDt, 5, 60);
    const TrialResult b = run_trial(preset(algo), kDt, 5, 60);
    ASSERT_EQ(a.log.size(), b.log.size()) << algo;
    for (std::size_t i = 0; i < a.log.size(); ++i) {
      EXPECT_EQ(a.log[i].steps, b.log[i].steps) << algo << " epoch " << i + 1;
    }
    EXPECT_EQ(a.agent->to_json(), b.agent->to_json()) << algo;
    const TrialResult c = run_trial(preset(algo), kDt, 6, 60);
    EXPECT_NE(a.agent->to_json(), c.agent->to_json()) << algo << ": the seed must matter";
  }
}

TEST(CartPoleTrial, SeedsOfTheParts) {
  EXPECT_NE(agent_seed(1), agent_seed(2));
  EXPECT_NE(epoch_seed(1, 1), epoch_seed(1, 2));
  EXPECT_NE(epoch_seed(1, 1), agent_seed(1));
  EXPECT_EQ(epoch_seed(7, 3), epoch_seed(7, 3));
}

TEST(CartPoleTrial, BadArgumentsAreUsageErrors) {
  EXPECT_THROW(run_trial(preset("cac"), 0.0, 1, 10), UsageError);
  EXPECT_THROW(run_trial(preset("cac"), kDt, 1, 0), UsageError);
  TrainConfig c = preset("cac");
  c.task.a_max = -1.0;
  EXPECT_THROW(run_trial(c, kDt, 1, 10), UsageError);
}

TEST(CartPoleTrial, DivergenceNamesEpochAndStep) {
  // An absurd critic step makes the value estimate blow up within the first epochs.
  TrainConfig c = preset("cac");
  set_param(c, "agent.critic.step_coef", "1e6");
  try {
    run_trial(c, kDt, 1, 100);
    FAIL() << "expected a RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("epoch"), std::string::npos) << what;
    EXPECT_NE(what.find("step"), std::string::npos) << what;
  }
}

TEST(CartPoleTrial, PresetsAreValidAndDistinct) {
  // Distinct: no two names give the same effective configuration (a second name for one
  // learner would label the same rows twice in a sweep), and no name is listed twice.
  std::map<std::string, std::string> name_of_config;
  const std::vector<std::string> names = preset_names();
  ASSERT_GE(names.size(), 2U);
  for (const auto& name : names) {
    const TrainConfig c = preset(name);
    EXPECT_NO_THROW(c.validate()) << name;
    const auto [it, inserted] = name_of_config.emplace(params_to_json(c).dump(), name);
    EXPECT_TRUE(inserted) << name << " has the configuration of " << it->second;
  }
  EXPECT_EQ(name_of_config.size(), names.size());
  EXPECT_THROW(preset("sarsa"), UsageError);
  using test::value_of;
  EXPECT_EQ(value_of(preset("pg"), "agent.algo"), "pg");
  EXPECT_EQ(value_of(preset("cac-nocritic"), "agent.critic.kind"), "none");
  EXPECT_EQ(value_of(preset("cac-linear"), "agent.critic.kind"), "linear");
  EXPECT_EQ(value_of(preset("cac"), "agent.actor.bias_input"), false);
  EXPECT_EQ(value_of(preset("cac-bias"), "agent.actor.bias_input"), true);
  EXPECT_EQ(value_of(preset("pg-bias"), "agent.actor.bias_input"), true);
}

// The -ct presets (issue 11) use the continuous-time actor rule; cac-linear-ct differs from
// cac-ct in the critic only; cac-nocritic-ct has no critic and its own tuned actor.
TEST(CartPoleTrial, ContinuousTimePresetsAreTheirFamilysAblations) {
  using test::value_of;
  for (const char* name : {"cac-ct", "pg-ct", "cac-nocritic-ct", "cac-linear-ct"}) {
    EXPECT_EQ(value_of(preset(name), "agent.actor.time_rule"), "continuous") << name;
  }
  EXPECT_EQ(value_of(preset("pg-ct"), "agent.algo"), "pg");
  auto with_critic = [](TrainConfig c, const char* kind) {
    set_param(c, "agent.critic.kind", kind);
    return params_to_json(c);
  };
  EXPECT_EQ(value_of(preset("cac-nocritic-ct"), "agent.critic.kind"), "none");
  EXPECT_EQ(with_critic(preset("cac-ct"), "linear"), params_to_json(preset("cac-linear-ct")));
  for (const auto& name : preset_names()) {
    // The swing-up presets (docs/swingup.md) are continuous-time too; asace has its own actor.
    const bool continuous =
        name.find("-ct") != std::string::npos || name.find("-swingup") != std::string::npos;
    if (value_of(preset(name), "agent.algo") == "asace") continue;
    EXPECT_EQ(value_of(preset(name), "agent.actor.time_rule"),
              continuous ? "continuous" : "per-step")
        << name;
  }
}

// The local-code presets (the slow mode) are -ct presets whose actor reads the odd Gaussian
// code; the critic is untouched (cac-rbf-ct's is cac-ct's). The -peak presets (issue 24) give
// the critic alone the quadratic upright features, the -critic-grid ones (issue 31) the whole
// upright grid: the actor reads the prefix before them. No other preset uses a code.
TEST(CartPoleTrial, LocalCodePresetsGiveOnlyTheActorTheOddCode) {
  using test::value_of;
  for (const auto& name : preset_names()) {
    const bool coded = name.find("-rbf-") != std::string::npos;
    const bool peak = name.ends_with("-peak") || name.ends_with("-critic-grid");
    const auto asace = value_of(preset(name), "agent.algo") == "asace";
    EXPECT_EQ(value_of(preset(name), "agent.actor_code.kind"), asace   ? nlohmann::json()
                                                               : coded ? "rbf-odd"
                                                               : peak  ? "prefix"
                                                                       : "none")
        << name;
  }
  EXPECT_EQ(value_of(preset("cac-rbf-ct"), "agent.critic"),
            value_of(preset("cac-ct"), "agent.critic"));
  EXPECT_EQ(value_of(preset("cac-rbf-ct"), "agent.critic.kind"), "cascade");
  EXPECT_EQ(value_of(preset("pg-rbf-ct"), "agent.algo"), "pg");
  EXPECT_EQ(value_of(preset("cac-nocritic-rbf-ct"), "agent.critic.kind"), "none");
}

TEST(CartPoleTrial, ConfigHasDottedKeys) {
  TrainConfig c = preset("cac");
  set_param(c, "task.a_max", "7.5");
  set_param(c, "agent.actor.noise_std", "0.03");
  EXPECT_EQ(c.task.a_max, 7.5);
  EXPECT_EQ(test::value_of(c, "agent.actor.noise_std"), 0.03);
  EXPECT_THROW(set_param(c, "task.nope", "1"), UsageError);
  TrainConfig d = preset("pg");
  params_from_json(d, params_to_json(c));
  EXPECT_EQ(params_to_json(d), params_to_json(c));
}

// The shipped policy (tests/data/cartpole_policy.json, written by
// `cac train --algo cac --seed 1 --out ...`) keeps the pole up for the whole 10 s on fresh
// starts when replayed greedily, i.e. without exploration noise.
TEST(CartPoleTrial, LearnedPolicyBalancesTenSecondsWithoutNoise) {
  const std::filesystem::path policy =
      std::filesystem::path(CAC_TEST_DATA_DIR) / "cartpole_policy.json";
  auto agent = core::load_agent(policy);
  agent->set_exploration(false);
  CartPoleTask task(preset("cac").task, kDt);
  constexpr int kStarts = 10;
  for (int i = 0; i < kStarts; ++i) {
    const EpochRecord e = run_epoch(*agent, task, epoch_seed(12345, i), i + 1);
    EXPECT_TRUE(e.success) << "start " << i << " fell after " << e.balanced_s << " s";
  }
}

TEST(CartPoleTrial, OneWinAndAFailureCapFollowTheTask) {
  CartPoleTaskParams p;
  p.successes_to_win = 1;
  p.max_failures = 5;
  {
    CartPoleTask task(p, kDt);
    const TrialResult t = run_trial_with(
        std::make_unique<ScriptedAgent>([](int e) { return e == 4; }, 0, 0), task, 1, 100);
    EXPECT_TRUE(t.success());
    EXPECT_EQ(t.epochs_to_success, 4);  // three failures, then the one win
  }
  CartPoleTask task(p, kDt);
  const TrialResult t = run_trial_with(
      std::make_unique<ScriptedAgent>([](int) { return false; }, 0, 0), task, 1, 100);
  EXPECT_EQ(t.outcome, TrialOutcome::Stuck);
  EXPECT_EQ(t.epochs, 5);  // rejected at the fifth failure, long before max_epochs
}

}  // namespace
}  // namespace cac::tasks
