// Tests of the task presets: paper2014 is the task's defaults, bsa1983 sets the 1983 rules,
// every preset is valid with every algorithm, and unknown names are usage errors.
#include "tasks/task_presets.h"

#include <algorithm>

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "base/error.h"
#include "base/params.h"

namespace cac::tasks {
namespace {

TEST(TaskPresets, Paper2014IsTheDefaultTask) {
  for (const auto& algo : preset_names()) {
    EXPECT_EQ(params_to_json(preset(algo, "paper2014")), params_to_json(preset(algo))) << algo;
  }
  EXPECT_EQ(kDefaultTask, "paper2014");
  EXPECT_DOUBLE_EQ(task_preset("paper2014").default_dt, 0.01);
}

// `cac train` without --algo: on paper2014 the preset without the slow mode (docs/results.md
// §5), on the other tasks, where it was not measured, the paper's cac.
TEST(TaskPresets, DefaultAlgorithmIsTheLocalCodeCacOnThePaperTaskOnly) {
  EXPECT_EQ(task_preset("paper2014").default_algo, "cac-rbf-ct");
  for (const auto& task : task_preset_names()) {
    if (task != "paper2014") {
      EXPECT_EQ(task_preset(task).default_algo, "cac") << task;
    }
  }
  const auto names = preset_names();
  for (const auto& task : task_preset_names()) {
    EXPECT_NE(std::find(names.begin(), names.end(), task_preset(task).default_algo), names.end());
  }
}

TEST(TaskPresets, Bsa1983SetsTheRulesOf1983) {
  const TrainConfig c = preset("asace", "bsa1983");
  EXPECT_EQ(c.task.actuation, sim::Actuation::Force);
  EXPECT_DOUBLE_EQ(c.task.f_max, 10.0);
  EXPECT_EQ(c.task.track, Track::Absolute);
  EXPECT_DOUBLE_EQ(c.task.fail_theta_deg, 12.0);
  EXPECT_DOUBLE_EQ(c.task.fail_x, 2.4);
  EXPECT_EQ(c.task.init_x, 0.0);
  EXPECT_EQ(c.task.init_theta_deg, 0.0);
  EXPECT_EQ(c.task.success_steps, 100000);
  EXPECT_EQ(c.task.successes_to_win, 1);
  EXPECT_EQ(c.task.max_failures, 100);
  EXPECT_EQ(c.task.observation, Observation::Boxes);  // from the asace preset
  EXPECT_DOUBLE_EQ(task_preset("bsa1983").default_dt, 0.02);
  EXPECT_TRUE(preset("cac", "bsa1983").task.observe_cart);
  EXPECT_EQ(preset("cac", "bsa1983").task.observation, Observation::Scaled);
}

// long: the paper's task with the cart observed on a fixed track and 60 s balances; nothing
// else differs from paper2014.
TEST(TaskPresets, LongIsThePaperTaskWithACartOnAFixedTrackAndLongBalances) {
  for (const auto& algo : preset_names()) {
    const TrainConfig c = preset(algo, "long");
    EXPECT_EQ(c.task.track, Track::Absolute) << algo;
    EXPECT_TRUE(c.task.observe_cart) << algo;
    EXPECT_DOUBLE_EQ(c.task.success_s, 60.0) << algo;
    TrainConfig paper = preset(algo, "paper2014");
    paper.task.track = c.task.track;
    paper.task.observe_cart = c.task.observe_cart;
    paper.task.success_s = c.task.success_s;
    EXPECT_EQ(params_to_json(c), params_to_json(paper)) << algo;
  }
}

// The long-horizon presets (E2) are their -ct family's learners on the long task: the same as
// --task long with their algorithm and critic, whatever --task is given.
TEST(TaskPresets, LongHorizonPresetsApplyTheLongTask) {
  const std::vector<std::pair<std::string, std::string>> family{
      {"cac-ct-long", "cac-ct"},
      {"cac-linear-ct-long", "cac-linear-ct"},
      {"cac-nocritic-ct-long", "cac-nocritic-ct"},
      {"pg-ct-long", "pg-ct"}};
  for (const auto& [name, base] : family) {
    const TrainConfig c = preset(name);
    const TrainConfig ct = preset(base, "long");
    EXPECT_EQ(params_to_json(c.task), params_to_json(ct.task)) << name;
    EXPECT_EQ(params_to_json(preset(name, "long")), params_to_json(c)) << name;
    EXPECT_EQ(c.agent.algo, ct.agent.algo) << name;
    EXPECT_EQ(c.agent.critic_kind, ct.agent.critic_kind) << name;
    EXPECT_EQ(c.agent.actor_time_rule, core::ActorTimeRule::Continuous) << name;
    EXPECT_EQ(c.agent.pg_baseline_rate_per_s, ct.agent.pg_baseline_rate_per_s) << name;
  }
}

TEST(TaskPresets, EveryPairIsValid) {
  for (const auto& task : task_preset_names()) {
    for (const auto& algo : preset_names()) {
      EXPECT_NO_THROW(preset(algo, task).validate()) << algo << " on " << task;
    }
  }
}

TEST(TaskPresets, UnknownTaskNamesTheFlag) {
  try {
    (void)task_preset("moon");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--task: unknown task 'moon' (paper2014 | bsa1983 | swingup | long)");
  }
  EXPECT_EQ(task_preset_list("|"), "paper2014|bsa1983|swingup|long");
}

}  // namespace
}  // namespace cac::tasks
