// Tests of tasks/sweep/sweep_plan.cpp: validation, canonical indices, the schedule and names.
#include "cac/tasks/sweep/sweep_plan.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "cac/base/error.h"
#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

TEST(SweepSchedule, SmallestDtFirstAndEveryTaskOnce) {
  const SweepPlan p = small_plan();
  const auto tasks = make_tasks(p);
  const auto order = schedule_order(p);
  ASSERT_EQ(order.size(), tasks.size());
  EXPECT_EQ(std::set<std::size_t>(order.begin(), order.end()).size(), tasks.size());
  for (std::size_t i = 1; i < order.size(); ++i) {
    EXPECT_LE(tasks[order[i - 1]].dt, tasks[order[i]].dt);
  }
  EXPECT_EQ(tasks[order[0]].algo, "cac");
  EXPECT_EQ(tasks[order[1]].algo, "pg");  // algorithms interleaved
}

TEST(SweepPlanValidate, RejectsBadValues) {
  const auto bad = [](auto edit) {
    SweepPlan p = small_plan();
    edit(p);
    EXPECT_THROW(p.validate(), UsageError);
  };
  bad([](SweepPlan& p) { p.algos.clear(); });
  bad([](SweepPlan& p) { p.algos = {"cac", "cac"}; });
  bad([](SweepPlan& p) { p.dts = {0.01, 0.0}; });
  bad([](SweepPlan& p) { p.dts = {-0.01}; });
  bad([](SweepPlan& p) { p.dts = {0.01, 0.01}; });
  bad([](SweepPlan& p) { p.trials = 0; });
  bad([](SweepPlan& p) { p.max_epochs = 0; });
  EXPECT_NO_THROW(small_plan().validate());
}

TEST(SweepPlan, IndicesAreCanonical) {
  const SweepPlan p = small_plan();
  EXPECT_EQ(p.cells(), 6U);
  EXPECT_EQ(p.tasks(), 24U);
  for (const auto& t : make_tasks(p)) {
    EXPECT_EQ(p.task_index(t.algo_index, t.dt_index, t.trial), t.index);
    EXPECT_EQ(t.index / static_cast<std::size_t>(p.trials), p.cell_index(t.algo_index, t.dt_index));
  }
}

TEST(SweepPlan, TrialNameHasWhatRerunsIt) {
  TrialTask t;
  t.algo = "cac";
  t.dt = 0.0025;
  t.trial = 3;
  t.seed = 42;
  EXPECT_EQ(trial_name(t), "trial cac dt=0.0025 #3 (seed 42)");
}

TEST(SweepPlan, JsonRecordsEveryField) {
  const nlohmann::json j = plan_to_json(small_plan());
  for (const char* key : {"version", "algos", "dts", "trials", "seed", "max_epochs", "task", "sets",
                          "configs", "presets", "seed_derivation"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.size(), 11U);
  EXPECT_EQ(j.at("dts").at(1).get<double>(), 0.01);
}

TEST(SweepPlan, JsonTextReadsBackAsTheSamePlan) {
  SweepPlan p = small_plan();
  p.dts = {0.1 + 0.2, 0.0025};  // doubles must come back exactly (0.30000000000000004)
  p.seed = (1ULL << 63U) - 1;   // the largest trial seed
  p.task = "bsa1983";           // every rank of an MPI sweep must run the same task
  const SweepPlan q = plan_from_json(nlohmann::json::parse(plan_to_json(p).dump()));
  EXPECT_EQ(plan_to_json(q), plan_to_json(p));
  EXPECT_EQ(q.dts, p.dts);
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(make_tasks(q).size(), p.tasks());
}

// The refusal of plan_from_json(j, "d/sweep.json"), or "accepted".
std::string refusal(const nlohmann::json& j) {
  try {
    (void)plan_from_json(j, "d/sweep.json");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SweepPlan, JsonWithoutAKeyIsRefused) {
  nlohmann::json j = plan_to_json(small_plan());
  j.erase("trials");
  EXPECT_EQ(refusal(j), "d/sweep.json: no key trials");
  EXPECT_EQ(refusal(nlohmann::json::array()), "d/sweep.json: not a sweep configuration");
}

// Every value is read checked, naming the file and the key: the fuzz finding (trials 4.4e123
// cast to int, undefined behaviour, then "--trials: must be >= 1, got -2147483648") among them.
TEST(SweepPlan, JsonValuesAreRangeCheckedBeforeConversion) {
  const auto with = [](const char* key, const nlohmann::json& v) {
    nlohmann::json j = plan_to_json(small_plan());
    j[key] = v;
    return refusal(j);
  };
  EXPECT_EQ(refusal(plan_to_json(small_plan())), "accepted");
  EXPECT_EQ(with("trials", 4.4e123),
            "d/sweep.json: key trials: 4.4e+123 is out of range for an integer (1 .. 2147483647)");
  EXPECT_EQ(with("trials", 0),
            "d/sweep.json: key trials: 0 is out of range for an integer (1 .. 2147483647)");
  EXPECT_EQ(with("max_epochs", 4294967297LL),
            "d/sweep.json: key max_epochs: 4294967297 is out of range for an integer (1 .. "
            "2147483647)");
  EXPECT_EQ(
      with("seed", -1),
      "d/sweep.json: key seed: -1 is out of range for an integer (0 .. 18446744073709551615)");
  EXPECT_EQ(with("trials", 2.5), "d/sweep.json: key trials: 2.5 is not an integer");
  EXPECT_EQ(with("dts", nlohmann::json::array({0.01, "x"})),
            "d/sweep.json: key dts[1]: expected a number, got \"x\"");
  EXPECT_EQ(with("algos", "cac"), "d/sweep.json: key algos: expected an array, got \"cac\"");
  EXPECT_EQ(with("version", 1), "d/sweep.json: key version: expected a string, got 1");
}

}  // namespace
}  // namespace cac::tasks
