// Tests of the run resolver: every preset on every task trains or is refused up front, aliases
// pin their task, --tuned-for keeps a pair's old meaning, flags beat a config file which beats
// the preset, keys the rules ignore are refused, and config.json reproduces its run.
#include "cac/tasks/presets/run_resolver.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../config_value.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/trial_limits.h"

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
  EXPECT_NE(test::value_of(tuned, "agent.actor.learning_rate"),
            test::value_of(untuned, "agent.actor.learning_rate"));
  EXPECT_EQ(params_to_json(tuned.task), params_to_json(untuned.task));
}

TEST(RunResolver, APresetIsRefusedOnATaskItDoesNotRunOn) {
  const std::string why = error_of(
      [] { resolve_learner(PresetStore::shipped(), "cac-rbf-ct", "swingup", std::nullopt); });
  // The tasks it runs on, in the store's order (its file's own list, without swingup).
  std::string own;
  for (const auto& t : PresetStore::shipped().learner("cac-rbf-ct", "--algo").task_names()) {
    own += (own.empty() ? "" : ", ") + t;
  }
  EXPECT_EQ(own.find("swingup"), std::string::npos);
  EXPECT_EQ(why, "--algo: preset cac-rbf-ct runs on tasks " + own +
                     ", not on swingup (cac presets cac-rbf-ct)");
}

TEST(RunResolver, DefaultsAreTheTasks) {
  const ResolvedRun r = resolve_run(RunRequest{});
  EXPECT_EQ(r.algo(), PresetStore::shipped().task("paper2014").default_algo);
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

// A --set key of an alternative the run does not choose is refused, naming the alternative
// that owns it (the tree of variants, base/params.h); within one --set batch the selectors go
// first, so their order does not matter.
TEST(RunResolver, KeysOfAnotherAlternativeAreRefusedNamingTheOwner) {
  RunRequest q = for_algo("cac");
  const auto refusal = [&](std::vector<std::string> sets) {
    q.sets = std::move(sets);
    return error_of([&] { resolve_run(q); });
  };
  EXPECT_EQ(refusal({"agent.critic.gamma=0.9"}),
            "--set: agent.critic.gamma: no longer a key: the critic's discount is exp(-dt/tau_c): "
            "set agent.tau_c [s]");
  EXPECT_EQ(refusal({"agent.critic.hidden_step=0.1"}),
            "--set: agent.critic.hidden_step belongs to agent.critic.step_rule=fixed; this run "
            "has step_rule=dt-scaled");
  EXPECT_EQ(refusal({"agent.critic.hidden_step=0.1", "agent.critic_step_rule=fixed"}), "");
  q.algo = "cac-ct";
  EXPECT_EQ(refusal({"agent.actor.trace_decay=0.9"}),
            "--set: agent.actor.trace_decay belongs to agent.actor.time_rule=per-step; this run "
            "has time_rule=continuous");
  q.algo = "pg";
  EXPECT_EQ(refusal({"agent.tau_c=2"}),
            "--set: agent.tau_c belongs to agent.algo=cac; this run has algo=pg");
  q.algo = "cac-linear";
  EXPECT_EQ(refusal({"agent.critic.hidden_units=3"}),
            "--set: agent.critic.hidden_units belongs to agent.critic.kind=cascade; this run has "
            "kind=linear");
  q.algo = "cac";
  EXPECT_EQ(refusal({"agent.actor_code.inputs=2"}),
            "--set: agent.actor_code.inputs belongs to agent.actor_code.kind=prefix; this run has "
            "kind=none");
  EXPECT_EQ(refusal({"agent.actor_code.kind=prefix", "agent.actor_code.inputs=2",
                     "agent.actor_code.centres=5"}),
            "--set: agent.actor_code.centres belongs to agent.actor_code.kind=rbf; this run has "
            "kind=prefix");
  EXPECT_EQ(refusal({"agent.actor_code.kind=prefix", "agent.actor_code.inputs=2"}), "");
  // no inputs: refused naming the key
  EXPECT_NE(refusal({"agent.actor_code.kind=prefix"}).find("actor_code.inputs"), std::string::npos);
  EXPECT_EQ(refusal({"task.f_max=5"}),
            "--set: task.f_max belongs to task.actuation=force; this run has "
            "actuation=acceleration");
  EXPECT_EQ(refusal({"task.rbf.x=4"}),
            "--set: task.rbf.x belongs to task.observation=rbf; this run has observation=scaled");
  // A user's switch keeps what both alternatives have: --algo cac with the linear critic is
  // cac-linear (its own keys only: it sets the kind and nothing else on paper2014).
  q.sets = {"agent.critic.kind=linear"};
  EXPECT_EQ(params_to_json(resolve_run(q).cfg()),
            params_to_json(resolve_run(for_algo("cac-linear")).cfg()));
}

// Issue 31's parts as registered parts: the coded critic's keys (by their first names too)
// exist once it is chosen, the mixed signal's under the cac algorithm only.
TEST(RunResolver, TheCodedCriticAndTheMixTakeTheirOwnKeys) {
  RunRequest q = for_algo("cac-boot-ct-2s");
  const auto refusal = [&](std::vector<std::string> sets) {
    q.sets = std::move(sets);
    return error_of([&] { resolve_run(q); });
  };
  EXPECT_NE(refusal({"agent.critic_code.centres=5"}).find("belongs to agent.critic.kind=coded"),
            std::string::npos);
  EXPECT_EQ(refusal({"agent.critic_code.centres=5", "agent.critic_kind=coded"}), "");
  EXPECT_EQ(refusal({"agent.critic.kind=coded", "agent.critic.inner=cascade",
                     "agent.critic.hidden_units=3", "agent.critic.step_gain=2"}),
            "");
  EXPECT_EQ(refusal({"agent.signal_mix.baseline_weight=0.5", "agent.critic_kind=none"}), "");
  q.algo = "pg-ct";
  EXPECT_NE(refusal({"agent.signal_mix.baseline_weight=0.5"}).find("belongs to agent.algo=cac"),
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
  EXPECT_DOUBLE_EQ(r.dt, 0.02);                                      // the file's
  EXPECT_EQ(r.seed, 9U);                                             // the flag's
  EXPECT_EQ(test::value_of(r.cfg(), "agent.actor.noise_std"), 0.2);  // the file's, not 0.05
  EXPECT_EQ(test::value_of(r.cfg(), "agent.actor.learning_rate"),
            test::value_of(preset("cac"), "agent.actor.learning_rate"));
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

// Every way a learner is chosen agrees, or the run is refused with one line naming both: a
// --set or a file's agent tree that trained asace under the default learner's label mislabelled
// it.
TEST_F(ConfigFile, ALearnerOtherThanThePresetsIsRefusedNamingBoth) {
  RunRequest q;
  q.sets = {"agent.algo=asace"};
  EXPECT_EQ(error_of([&] { resolve_run(q); }),
            "--set agent.algo asace conflicts with the default learner " +
                PresetStore::shipped().task("paper2014").default_algo +
                " of task paper2014 (a cac learner): the run would be labelled with the other; "
                "drop one of them");
  q = for_algo("pg");
  q.sets = {"agent.algo=cac"};
  EXPECT_EQ(error_of([&] { resolve_run(q); }).find("--set agent.algo cac conflicts with --algo pg"),
            0U);
  q.sets = {"agent.algo=pg"};  // the preset's own learner: no conflict
  EXPECT_EQ(error_of([&] { resolve_run(q); }), "");

  // A file's agent tree against its own algo, and against --algo.
  nlohmann::json j = resolve_run(for_algo("cac")).config_json("test");
  j["agent"]["algo"] = "asace";
  write(j);
  RunRequest f;
  f.config_file = file_.string();
  const std::string where = "--config " + file_.string();
  EXPECT_EQ(error_of([&] { resolve_run(f); })
                .find(where + ": key agent.algo asace conflicts with " + where +
                      ": key algo cac (a cac learner)"),
            0U);
  j = resolve_run(for_algo("cac")).config_json("test");
  j["algo"] = "pg";
  j["preset"] = "pg";
  write(j);  // algo pg over a cac agent tree
  EXPECT_EQ(error_of([&] {
              resolve_run(f);
            }).find(where + ": key agent.algo cac conflicts with " + where + ": key algo pg"),
            0U);
  write({{"agent", {{"algo", "asace"}}}});
  f.algo = "pg";
  EXPECT_EQ(error_of([&] {
              resolve_run(f);
            }).find(where + ": key agent.algo asace conflicts with --algo pg"),
            0U);
}

TEST(RunResolver, AConfigBesideAPolicyMustNameItsLearner) {
  const nlohmann::json cfg = {{"agent", {{"algo", "pg"}}}};
  EXPECT_EQ(
      error_of([&] { check_config_learner(cfg, "--config c.json", "cac", "--policy p.json"); }),
      "--config c.json: key agent.algo pg conflicts with --policy p.json (a cac learner); "
      "drop one of them");
  EXPECT_EQ(error_of([&] { check_config_learner(cfg, "c", "pg", "p"); }), "");
  EXPECT_EQ(error_of([&] { check_config_learner(nlohmann::json::object(), "c", "cac", "p"); }), "");
}

// dt and the task are named where they came from: the flag, the file's key, the task's default.
TEST_F(ConfigFile, DtAndTaskAreNamedWhereTheyCameFrom) {
  write({{"algo", "cac"}, {"dt", 1e-7}});
  RunRequest q;
  q.config_file = file_.string();
  const std::string where = "--config " + file_.string();
  EXPECT_EQ(error_of([&] { resolve_run(q); }),
            where + ": key dt: must be in [1e-05, 1] s, got 1e-07");
  q.dt = 2.0;
  EXPECT_EQ(error_of([&] { resolve_run(q); }), "--dt: must be in [1e-05, 1] s, got 2");
  write({{"algo", "cac"}, {"task_preset", "moon"}});
  q.dt.reset();
  EXPECT_EQ(
      error_of([&] { resolve_run(q); }).find(where + ": key task_preset: unknown task 'moon'"), 0U);
}

}  // namespace
}  // namespace cac::tasks
