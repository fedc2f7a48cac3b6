// Tests of the run resolver: every preset on every task trains or is refused up front, aliases
// pin their task, --tuned-for keeps a pair's old meaning, flags beat a config file which beats
// the preset, keys the rules ignore are refused, and config.json reproduces its run.
#include "tasks/presets/run_resolver.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/error.h"
#include "base/params.h"
#include "tasks/cartpole/trial_limits.h"

namespace cac::tasks {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

// A request for `algo` and nothing else. (Assigning to a default-constructed request's optional
// string trips GCC 12's -Wmaybe-uninitialized, a known false positive.)
RunRequest for_algo(const std::string& algo) {
  RunRequest q;
  q.algo.emplace(algo);
  return q;
}

// The item of issue 21: `cac train --algo A --task T` for every shipped A and T either trains
// (here: one epoch of the real trial) or is refused before anything runs, with one line naming
// the tasks A runs on.
TEST(RunResolver, EveryPresetOnEveryTaskTrainsOneEpochOrIsRefusedUpFront) {
  const PresetStore& store = PresetStore::shipped();
  int trained = 0;
  int refused = 0;
  for (const auto& algo : store.learner_names()) {
    for (const auto& task : store.task_names()) {
      RunRequest q;
      q.algo = algo;
      q.task = task;
      q.max_epochs = 1;
      std::optional<ResolvedRun> run;
      const std::string why = error_of([&] { run = resolve_run(q, store); });
      if (!why.empty()) {
        ++refused;
        const bool names_tasks = why.find(" runs on task") != std::string::npos ||
                                 why.find(" is ") != std::string::npos;  // an alias's line
        EXPECT_TRUE(names_tasks) << algo << " on " << task << ": " << why;
        EXPECT_EQ(why.find('\n'), std::string::npos) << why;
        continue;
      }
      ++trained;
      const TrialResult t = run_trial(run->cfg(), run->dt, run->seed, run->max_epochs);
      EXPECT_EQ(t.epochs, 1) << algo << " on " << task;
      EXPECT_EQ(run->learner.task, task);
    }
  }
  EXPECT_GT(trained, 0);
  EXPECT_GT(refused, 0);
}

TEST(RunResolver, AnAliasPinsItsTaskAndEqualsItsLearnerThere) {
  const PresetStore& store = PresetStore::shipped();
  const LearnerRun a = resolve_learner(store, "cac-ct-long", std::nullopt, std::nullopt);
  const LearnerRun b = resolve_learner(store, "cac-ct", "long", std::nullopt);
  EXPECT_EQ(params_to_json(a.cfg), params_to_json(b.cfg));
  EXPECT_EQ(a.algo, "cac-ct-long");  // the name asked for: trial seeds derive from it
  EXPECT_EQ(a.preset, "cac-ct");
  EXPECT_EQ(a.task, "long");
  EXPECT_EQ(error_of([&] { resolve_learner(store, "cac-ct-long", "paper2014", std::nullopt); }),
            "--algo cac-ct-long is cac-ct on task long: for task paper2014 use --algo cac-ct "
            "--task paper2014");
}

// The long task's section is cac-ct's E2 tuning; --tuned-for paper2014 runs cac-ct's own values
// on the long task (what `--algo cac-ct --task long` meant before the presets became data).
TEST(RunResolver, TunedForKeepsTheOldMeaningOfAPair) {
  const PresetStore& store = PresetStore::shipped();
  const TrainConfig tuned = resolve_learner(store, "cac-ct", "long", std::nullopt).cfg;
  const TrainConfig untuned = resolve_learner(store, "cac-ct", "long", "paper2014").cfg;
  TrainConfig expected = preset("cac-ct");
  apply_keys(expected, store.task("long").set, "long");
  EXPECT_EQ(params_to_json(untuned), params_to_json(expected));
  EXPECT_NE(tuned.agent.actor.learning_rate, untuned.agent.actor.learning_rate);
  EXPECT_EQ(params_to_json(tuned.task), params_to_json(untuned.task));
}

TEST(RunResolver, APresetIsRefusedOnATaskItDoesNotRunOn) {
  const std::string why = error_of(
      [] { resolve_learner(PresetStore::shipped(), "cac-rbf-ct", "swingup", std::nullopt); });
  EXPECT_EQ(why,
            "--algo: preset cac-rbf-ct runs on tasks paper2014, bsa1983, long, not on swingup "
            "(cac presets cac-rbf-ct)");
}

TEST(RunResolver, DefaultsAreTheTasks) {
  const ResolvedRun r = resolve_run(RunRequest{});
  EXPECT_EQ(r.algo(), "cac-rbf-ct");
  EXPECT_EQ(r.learner.task, "paper2014");
  EXPECT_DOUBLE_EQ(r.dt, 0.01);
  EXPECT_EQ(r.seed, 1U);
  EXPECT_EQ(r.max_epochs, kDefaultMaxEpochs);
  RunRequest q;
  q.task = "bsa1983";
  const ResolvedRun b = resolve_run(q);
  EXPECT_EQ(b.algo(), "cac");
  EXPECT_DOUBLE_EQ(b.dt, 0.02);
}

TEST(RunResolver, KeysTheRulesIgnoreAreRefusedNamingTheRule) {
  RunRequest q = for_algo("cac");
  q.sets = {"agent.critic.gamma=0.9"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("derived from agent.tau_c"), std::string::npos);
  q.sets = {"agent.critic.hidden_step=0.1"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("agent.critic_step_rule=dt-scaled"),
            std::string::npos);
  q.sets = {"agent.critic_step_rule=fixed", "agent.critic.hidden_step=0.1"};
  EXPECT_EQ(error_of([&] { resolve_run(q); }), "");
  q.algo = "cac-ct";
  q.sets = {"agent.actor.trace_decay=0.9"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("agent.actor_time_rule=continuous"),
            std::string::npos);
  q.algo = "pg";
  q.sets = {"agent.tau_c=2"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("agent.algo=pg has no critic"),
            std::string::npos);
  q.algo = "cac";
  q.sets = {"agent.actor_code.inputs=2"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("agent.actor_code.kind=prefix only"),
            std::string::npos);
  q.sets = {"agent.actor_code.kind=prefix", "agent.actor_code.inputs=2",
            "agent.actor_code.centres=5"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("agent.actor_code.kind=prefix reads"),
            std::string::npos);
  q.sets = {"agent.actor_code.kind=prefix", "agent.actor_code.inputs=2"};
  EXPECT_EQ(error_of([&] { resolve_run(q); }), "");
  q.sets = {"agent.actor_code.kind=prefix"};  // no inputs: refused naming the key
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("actor_code.inputs"), std::string::npos);
  q.sets = {"agent.critic_code.centres=5"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("agent.critic_kind=coded only"),
            std::string::npos);
  q.sets = {"agent.critic_kind=coded", "agent.critic_code.centres=5"};
  EXPECT_EQ(error_of([&] { resolve_run(q); }), "");
  // The mixed signal: its keys need algo cac; the slow critic's, a slow weight; the baseline's
  // rate is used by cac once the mix has a baseline weight.
  q.sets = {"agent.signal_mix.slow_tau_c=3"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("signal_mix.slow_weight > 0 only"),
            std::string::npos);
  q.sets = {"agent.pg_baseline_rate=0.01"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("agent.algo=pg and agent.signal_mix"),
            std::string::npos);
  q.sets = {"agent.signal_mix.baseline_weight=0.5", "agent.pg_baseline_rate=0.01",
            "agent.critic_kind=none"};
  EXPECT_EQ(error_of([&] { resolve_run(q); }), "");
  q.algo = "pg";
  q.sets = {"agent.signal_mix.baseline_weight=0.5"};
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("mixes the TD error of agent.algo=cac"),
            std::string::npos);
}

class ConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ =
        fs::temp_directory_path() /
        ("cac_resolver_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".json");
  }
  void TearDown() override { fs::remove(file_); }
  void write(const nlohmann::json& j) { std::ofstream(file_) << j.dump(2); }
  fs::path file_;
};

// config.json holds everything: read back, it reproduces the run exactly, whatever chose the
// task (here an alias).
TEST_F(ConfigFile, ConfigJsonReproducesItsRun) {
  RunRequest q = for_algo("cac-swingup-gated");
  q.seed = 7;
  q.sets = {"agent.actor.noise_std=0.25"};
  const ResolvedRun r = resolve_run(q);
  EXPECT_EQ(r.learner.task, "swingup");
  write(r.config_json("test"));
  RunRequest again;
  again.config_file = file_.string();
  const ResolvedRun s = resolve_run(again);
  EXPECT_EQ(params_to_json(s.cfg()), params_to_json(r.cfg()));
  EXPECT_EQ(s.algo(), "cac-swingup-gated");
  EXPECT_EQ(s.learner.task, "swingup");
  EXPECT_EQ(s.seed, 7U);
  EXPECT_DOUBLE_EQ(s.dt, r.dt);
}

// Earlier versions recorded "task_preset": "paper2014" for an alias pinned to another task; such
// a file still loads, on the alias's task.
TEST_F(ConfigFile, AnEarlierVersionsMislabelledFileStillLoads) {
  const RunRequest q = for_algo("cac-swingup-gated");
  nlohmann::json j = resolve_run(q).config_json("0.1.0");
  j["task_preset"] = "paper2014";
  j.erase("preset");
  j.erase("tuned_for");
  write(j);
  RunRequest again;
  again.config_file = file_.string();
  const ResolvedRun s = resolve_run(again);
  EXPECT_EQ(s.learner.task, "swingup");
  EXPECT_EQ(params_to_json(s.cfg()), params_to_json(resolve_run(q).cfg()));
}

TEST_F(ConfigFile, FlagsBeatTheFileWhichBeatsThePreset) {
  write({{"algo", "cac"}, {"dt", 0.02}, {"seed", 5}, {"agent", {{"actor", {{"noise_std", 0.2}}}}}});
  RunRequest q;
  q.config_file = file_.string();
  q.seed = 9;
  const ResolvedRun r = resolve_run(q);
  EXPECT_DOUBLE_EQ(r.dt, 0.02);                   // the file's
  EXPECT_EQ(r.seed, 9U);                          // the flag's
  EXPECT_EQ(r.cfg().agent.actor.noise_std, 0.2);  // the file's over the preset's 0.05
  EXPECT_EQ(r.cfg().agent.actor.learning_rate, preset("cac").agent.actor.learning_rate);
  q.algo = "pg";
  EXPECT_NE(error_of([&] { resolve_run(q); }).find("--algo pg conflicts with --config"),
            std::string::npos);
}

TEST_F(ConfigFile, AnOutOfRangeIntegerIsRefusedWithTheKey) {
  write({{"algo", "cac"}, {"max_epochs", 1e30}});
  RunRequest q;
  q.config_file = file_.string();
  const std::string why = error_of([&] { resolve_run(q); });
  EXPECT_NE(why.find("key max_epochs: 1e+30 is out of range for an integer"), std::string::npos)
      << why;
}

}  // namespace
}  // namespace cac::tasks
