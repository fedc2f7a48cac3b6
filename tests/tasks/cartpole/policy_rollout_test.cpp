// Tests of the policy roll-out and evaluation: with exploration off the actor does not learn, so
// an evaluation's episode k depends on the saved weights and k alone (any order, any earlier
// episodes); the episode follows the task's protocol; the bounds are refused.
#include "cac/tasks/cartpole/policy_rollout.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "cac/base/error.h"
#include "cac/core/agent.h"
#include "cac/tasks/cartpole/cartpole_trial.h"
#include "cac/tasks/presets/run_resolver.h"

namespace cac::tasks {
namespace {

constexpr double kDt = 0.01;

// A partly trained agent: a few epochs, so that its episodes differ from one another.
std::unique_ptr<core::Agent> trained(const TrainConfig& c) { return run_trial(c, kDt, 3, 6).agent; }

TEST(PolicyEvaluation, EpisodeKDependsOnTheWeightsAndKAlone) {
  TrainConfig c = preset("cac");
  c.task.success_s = 100.0;  // long enough for episodes to differ
  const auto agent = trained(c);
  const nlohmann::json saved = agent->to_json();
  auto a = core::agent_from_json(saved);
  const PolicyEvaluation ev = evaluate_policy(*a, c.task, kDt, 6, 11);
  ASSERT_EQ(ev.returns.size(), 6u);
  // Each episode again, last first, each on a fresh copy of the saved agent.
  for (int k = 6; k >= 1; --k) {
    auto fresh = core::agent_from_json(saved);
    const EpochRecord rec = evaluate_episode(*fresh, c.task, kDt, 11, k);
    EXPECT_EQ(rec.episode_return, ev.returns[static_cast<std::size_t>(k - 1)]) << k;
    EXPECT_EQ(rec.steps, ev.lengths[static_cast<std::size_t>(k - 1)]) << k;
  }
  // The actor's weights are those saved (the critic, which no action reads, may learn).
  const nlohmann::json after = a->to_json()["state"]["actor"];
  EXPECT_EQ(after["output_weights"], saved["state"]["actor"]["output_weights"]);
  EXPECT_EQ(after["hidden_weights"], saved["state"]["actor"]["hidden_weights"]);
}

TEST(PolicyEvaluation, AnEpisodeFollowsTheTasksProtocol) {
  TrainConfig c = preset("cac");
  const auto agent = trained(c);
  const PolicyEvaluation ev = evaluate_policy(*agent, c.task, kDt, 20, 4);
  const long long success_steps = success_steps_for(c.task.success_s, kDt);
  for (std::size_t i = 0; i < ev.returns.size(); ++i) {
    // paper2014: -1 at the failing step, 0 at every other; a success ends at success_s.
    const bool failed = ev.returns[i] == c.task.reward_fail;
    EXPECT_TRUE(failed || ev.returns[i] == 0.0) << ev.returns[i];
    EXPECT_LE(ev.lengths[i], success_steps);
    if (!failed) {
      EXPECT_EQ(ev.lengths[i], success_steps);
    }
  }
}

TEST(PolicyEvaluation, BoundsAndShapesAreRefused) {
  TrainConfig c = preset("cac");
  const auto agent = trained(c);
  EXPECT_THROW(evaluate_policy(*agent, c.task, kDt, 0, 1), UsageError);
  EXPECT_THROW(evaluate_policy(*agent, c.task, kDt, kMaxEvaluationEpisodes + 1, 1), UsageError);
  const TrainConfig boxes = preset("asace");  // 162 box inputs, not cac's observation
  EXPECT_THROW(evaluate_episode(*agent, boxes.task, kDt, 1, 1), UsageError);
}

}  // namespace
}  // namespace cac::tasks
