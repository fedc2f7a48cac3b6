// Tests of tasks/sweep/sweep_request.cpp: a flag given wins, a flag left out takes the stored
// sweep.json's value and else its default, and a stored value is read checked, named by its file
// and key.
#include "cac/tasks/sweep/sweep_request.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

// Two tasks: "t" with its time steps, "u" with others; any other name is unknown.
PlanDefaults defaults() {
  PlanDefaults d;
  d.algos = {"cac", "pg"};
  d.trials = 3;
  d.seed = 4;
  d.max_epochs = 50;
  d.task = [](const std::vector<std::string>& algos) { return algos.size() > 1 ? "t" : "u"; };
  d.dts = [](const std::string& task, const std::string& where) {
    if (task == "t") return std::vector<double>{0.02, 0.01};
    if (task == "u") return std::vector<double>{0.04};
    throw UsageError(where + ": unknown task '" + task + "'");
  };
  return d;
}

std::string refusal(const PlanRequest& q, const std::optional<nlohmann::json>& stored) {
  try {
    (void)request_plan(q, defaults(), stored, "d");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SweepRequest, DefaultsWithoutFlagsOrAStoredPlan) {
  const SweepPlan p = request_plan(PlanRequest{}, defaults(), std::nullopt, "d");
  EXPECT_EQ(p.algos, (std::vector<std::string>{"cac", "pg"}));
  EXPECT_EQ(p.task, "t");
  EXPECT_EQ(p.dts, (std::vector<double>{0.02, 0.01}));
  EXPECT_EQ(p.trials, 3);
  EXPECT_EQ(p.seed, 4U);
  EXPECT_EQ(p.max_epochs, 50);
  EXPECT_FALSE(p.tuned_for.has_value());
  EXPECT_TRUE(p.sets.empty());
}

TEST(SweepRequest, FlagsBeatTheStoredPlanWhichBeatsTheDefaults) {
  const nlohmann::json stored = {{"algos", {"cac"}}, {"task", "u"},     {"dts", {0.005}},
                                 {"trials", 7},      {"seed", 11},      {"max_epochs", 70},
                                 {"sets", {"a=1"}},  {"tuned_for", "t"}};
  SweepPlan p = request_plan(PlanRequest{}, defaults(), stored, "d");
  EXPECT_EQ(p.algos, (std::vector<std::string>{"cac"}));
  EXPECT_EQ(p.task, "u");
  EXPECT_EQ(p.dts, (std::vector<double>{0.005}));
  EXPECT_EQ(p.trials, 7);
  EXPECT_EQ(p.seed, 11U);
  EXPECT_EQ(p.max_epochs, 70);
  EXPECT_EQ(p.sets, (std::vector<std::string>{"a=1"}));
  EXPECT_EQ(p.tuned_for, "t");
  PlanRequest q;
  q.trials = 9;
  q.task = "t";
  q.dts = std::vector<double>{};  // given empty: the task's own
  p = request_plan(q, defaults(), stored, "d");
  EXPECT_EQ(p.trials, 9);
  EXPECT_EQ(p.task, "t");
  EXPECT_EQ(p.dts, (std::vector<double>{0.02, 0.01}));
  EXPECT_EQ(p.seed, 11U);
}

// A stored value is refused naming the file and key, an unknown stored task too (not as --task).
TEST(SweepRequest, StoredValuesAreReadCheckedAndNamedByFileAndKey) {
  EXPECT_EQ(refusal(PlanRequest{}, nlohmann::json{{"trials", 4.4e123}}),
            "d/sweep.json: key trials: 4.4e+123 is out of range for an integer (1 .. 2147483647)");
  EXPECT_EQ(refusal(PlanRequest{}, nlohmann::json{{"tuned_for", 3}}),
            "d/sweep.json: key tuned_for: expected a string, got 3");
  EXPECT_EQ(refusal(PlanRequest{}, nlohmann::json{{"task", "moon"}}),
            "d/sweep.json: key task: unknown task 'moon'");
  PlanRequest q;
  q.task = "moon";
  EXPECT_EQ(refusal(q, std::nullopt), "--task: unknown task 'moon'");
}

TEST_F(SweepDir, TheStoredPlanIsReadAsAnObjectOrNotAtAll) {
  fs::create_directories(dir("d"));
  EXPECT_FALSE(read_stored_plan(dir("d")).has_value());
  write_file_atomic(dir("d") / kSweepJson, "[1, 2]");
  try {
    (void)read_stored_plan(dir("d"));
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), (dir("d") / kSweepJson).string() +
                                         ": expected a JSON object (a sweep configuration), got "
                                         "an array");
  }
  write_file_atomic(dir("d") / kSweepJson, R"({"trials": 5})");
  EXPECT_EQ(read_stored_plan(dir("d"))->at("trials"), 5);
}

}  // namespace
}  // namespace cac::tasks
