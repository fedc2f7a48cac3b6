// Tests of the value map: grid layout, reading without learning (the agent's weights, saved
// before and after, are identical, and a second map equals the first), and bad grids.
#include "cac/tasks/cartpole/value_map.h"
#include "cac/tasks/presets/run_resolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cac/base/error.h"
#include "cac/tasks/cartpole/cartpole_trial.h"

namespace cac::tasks {
namespace {

TEST(ValueMap, ReadsTheLearnerWithoutChangingIt) {
  const TrainConfig cfg = preset("cac-swingup");
  // A few learning epochs, so that the critic's and the actor's weights are not at their start.
  TrialResult t = run_trial(cfg, 0.01, 5, 2);
  CartPoleTask task(cfg.task, 0.01);
  ValueMapGrid g;
  g.theta_points = 9;
  g.theta_dot_points = 5;
  const auto weights = [&] {  // every unit's weights (traces may change: act() records them)
    const auto c = t.agent->to_json().at("state").at("critic");
    std::string w;
    for (const auto& unit : c.at("hidden")) w += unit.at("weights").dump();
    return w + c.at("readout").at("weights").dump();
  };
  const auto actor = [&] { return t.agent->to_json()["state"]["actor"]["output_weights"].dump(); };
  const std::string critic_before = weights();
  const std::string actor_before = actor();
  const auto a = value_map(*t.agent, task, g);
  const auto b = value_map(*t.agent, task, g);
  EXPECT_EQ(weights(), critic_before);
  EXPECT_EQ(actor(), actor_before);
  ASSERT_EQ(a.size(), 45U);
  EXPECT_DOUBLE_EQ(a.front().theta, -std::numbers::pi);
  EXPECT_DOUBLE_EQ(a[8].theta, std::numbers::pi);
  EXPECT_DOUBLE_EQ(a.front().theta_dot, -g.theta_dot_max);
  EXPECT_DOUBLE_EQ(a.back().theta_dot, g.theta_dot_max);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].value, b[k].value);
    EXPECT_EQ(a[k].action, b[k].action);
    EXPECT_LE(std::abs(a[k].action), 1.0);
  }
  // theta = -pi and +pi are the same hanging pole.
  EXPECT_DOUBLE_EQ(a[0].value, a[8].value);
}

TEST(ValueMap, RefusesBadGrids) {
  const TrainConfig cfg = preset("cac-swingup");
  CartPoleTask task(cfg.task, 0.01);
  auto agent = core::make_agent(cfg.agent, 0.01, task.observation_dim(), 1, 1);
  ValueMapGrid g;
  g.theta_points = 1;
  EXPECT_THROW(value_map(*agent, task, g), UsageError);
  g = ValueMapGrid{};
  g.theta_dot_max = 0.0;
  EXPECT_THROW(value_map(*agent, task, g), UsageError);
}

}  // namespace
}  // namespace cac::tasks
