// Tests of the preset files: the shipped ones load and keep every old name, `extends` is a JSON
// merge patch (keys replace, objects merge, null removes a task), and a bad file is refused
// with its path and key.
#include "cac/tasks/presets/preset_store.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../config_value.h"
#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/tasks/presets/run_resolver.h"

namespace cac::tasks {
namespace {

namespace fs = std::filesystem;

// The 26 names of `cac train --algo` before the presets became data: each must still resolve.
const std::vector<std::string> kOldNames{"cac",
                                         "pg",
                                         "cac-nocritic",
                                         "cac-linear",
                                         "cac-bias",
                                         "pg-bias",
                                         "asace",
                                         "cac-ct",
                                         "pg-ct",
                                         "cac-nocritic-ct",
                                         "cac-linear-ct",
                                         "cac-rbf-ct",
                                         "pg-rbf-ct",
                                         "cac-nocritic-rbf-ct",
                                         "cac-ct-long",
                                         "cac-linear-ct-long",
                                         "cac-nocritic-ct-long",
                                         "pg-ct-long",
                                         "cac-swingup",
                                         "cac-linear-swingup",
                                         "cac-nocritic-swingup",
                                         "pg-swingup",
                                         "cac-swingup-gated",
                                         "cac-linear-swingup-gated",
                                         "cac-nocritic-swingup-gated",
                                         "pg-swingup-gated"};

// A scratch preset folder with one task, removed at the end of the test.
class PresetDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cac_presets_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "tasks");
    write("tasks/t.json",
          R"({"name": "t", "summary": "a task", "default_dt": 0.01, "default_dts": [0.01],
              "default_algo": "a", "set": {"task.a_max": 5.0}})");
    write("tasks/u.json",
          R"({"name": "u", "summary": "another", "default_dt": 0.02, "default_dts": [0.02],
              "default_algo": "a", "set": {}})");
    write("a.json", R"({"name": "a", "summary": "base", "provenance": {"tuned": true, "task": "t"},
              "set": {"agent.actor.learning_rate": 2.0, "agent.actor.noise_std": 0.1},
              "tasks": {"t": {}, "u": {"set": {"agent.actor.noise_std": 0.3}}}})");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST(PresetStore, ShippedPresetsKeepEveryOldName) {
  const PresetStore& store = PresetStore::shipped();
  const std::vector<std::string> names = store.learner_names();
  for (const auto& n : kOldNames) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  // The tasks are the files of presets/tasks/, the default one first, then by name.
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(store.dir() / "tasks")) {
    if (e.path().extension() == ".json") files.push_back(e.path().stem().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> listed = store.task_names();
  ASSERT_FALSE(listed.empty());
  EXPECT_EQ(listed.front(), kDefaultTask);
  EXPECT_TRUE(std::is_sorted(listed.begin() + 1, listed.end()));
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, files);
  // Each task's default learner is its file's default_algo, a shipped learner name.
  for (const auto& t : files) {
    std::ifstream in(store.dir() / "tasks" / (t + ".json"));
    const std::string algo = nlohmann::json::parse(in).at("default_algo").get<std::string>();
    EXPECT_EQ(store.task(t).default_algo, algo) << t;
    EXPECT_NE(std::find(names.begin(), names.end(), algo), names.end()) << t;
  }
  EXPECT_DOUBLE_EQ(store.task("paper2014").default_dt, 0.01);
  EXPECT_DOUBLE_EQ(store.task("bsa1983").default_dt, 0.02);
  // The paper's task is the defaults of CartPoleTaskParams: its file sets nothing.
  EXPECT_TRUE(store.task("paper2014").set.empty());
}

// Every shipped learner records where its numbers come from, and every task it is tuned for
// names the docs that record the tuning.
TEST(PresetStore, EveryShippedPresetHasAProvenance) {
  const PresetStore& store = PresetStore::shipped();
  for (const auto& n : store.learner_names()) {
    const LearnerPreset p = store.learner(n, "test");
    if (p.is_alias()) continue;
    EXPECT_TRUE(p.provenance.contains("tuned")) << n;
    EXPECT_TRUE(p.provenance.contains("docs") || p.provenance.contains("note")) << n;
  }
}

TEST_F(PresetDir, ExtendsIsAMergePatch) {
  write("b.json", R"({"name": "b", "extends": "a", "summary": "child",
                      "provenance": {"tuned": false, "note": "x"},
                      "set": {"agent.actor.learning_rate": 4.0},
                      "tasks": {"u": null}})");
  const PresetStore store(dir_);
  const LearnerPreset b = store.learner("b", "--algo");
  EXPECT_EQ(b.set.at("agent.actor.learning_rate"), 4.0);  // replaced
  EXPECT_EQ(b.set.at("agent.actor.noise_std"), 0.1);      // inherited
  EXPECT_TRUE(b.supports("t"));
  EXPECT_FALSE(b.supports("u"));  // removed by null
  EXPECT_EQ(b.chain, (std::vector<std::string>{"b", "a"}));
  const LearnerPreset a = store.learner("a", "--algo");
  EXPECT_EQ(a.task_names(), (std::vector<std::string>{"t", "u"}));
  EXPECT_EQ(a.tuned_tasks(), (std::vector<std::string>{"t"}));
}

// A run without --task of a preset that does not run on paper2014 takes the first task the
// nearest file of its chain gives a section of its own: a task added to the root (inherited)
// does not become the default of a preset made for another, whatever their names' order.
TEST_F(PresetDir, ThePresetsOwnSectionIsItsDefaultTaskNotAnInheritedOne) {
  write("b.json", R"({"name": "b", "extends": "a", "summary": "made for u",
                      "provenance": {"tuned": false, "note": "x"},
                      "tasks": {"u": {"set": {"agent.actor.learning_rate": 3.0}}}})");
  write("c.json", R"({"name": "c", "extends": "b", "summary": "no section of its own",
                      "provenance": {"tuned": false, "note": "x"}})");
  const PresetStore store(dir_);
  EXPECT_EQ(store.learner("a", "--algo").home_task, "t");
  EXPECT_EQ(store.learner("b", "--algo").task_names(), (std::vector<std::string>{"t", "u"}));
  EXPECT_EQ(store.learner("b", "--algo").home_task, "u");
  EXPECT_EQ(store.learner("c", "--algo").home_task, "u");
  EXPECT_EQ(resolve_learner(store, "c", std::nullopt, std::nullopt).task, "u");
}

TEST_F(PresetDir, APresetFileWorksLikeAName) {
  const PresetStore store(dir_);
  // Outside the store's folder, where a name is optional.
  const fs::path mine = dir_.string() + "_mine.json";
  std::ofstream(mine) << R"({"extends": "a", "summary": "mine", "provenance": {"tuned": false},
                            "set": {"agent.actor.learning_rate": 8.0}})";
  const LearnerPreset p = store.learner(mine.string(), "--algo");
  fs::remove(mine);
  EXPECT_EQ(p.name, mine.stem().string());  // the file's stem, as it has no name
  EXPECT_EQ(p.set.at("agent.actor.learning_rate"), 8.0);
  EXPECT_TRUE(p.supports("u"));
}

void expect_refused(const fs::path& dir, const std::string& fragment) {
  try {
    const PresetStore store(dir);
    FAIL() << "accepted; expected: " << fragment;
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST_F(PresetDir, AnUnknownKeyIsRefusedWithFileAndKey) {
  write("b.json", R"({"name": "b", "extends": "a", "summary": "s", "provenance": {},
                      "set": {"agent.actor.noise": 0.1}})");
  expect_refused(dir_, "b.json: set: config: unknown key 'agent.actor.noise'");
}

TEST_F(PresetDir, AWrongTypeIsRefusedWithFileAndKey) {
  write("b.json", R"({"name": "b", "extends": "a", "summary": "s", "provenance": {},
                      "set": {"agent.actor.learning_rate": "fast"}})");
  expect_refused(dir_, "b.json: set: config key agent.actor.learning_rate: expected a number");
}

TEST_F(PresetDir, AnExtendsCycleIsRefused) {
  write("b.json", R"({"name": "b", "extends": "c", "summary": "s", "provenance": {}})");
  write("c.json", R"({"name": "c", "extends": "b", "summary": "s", "provenance": {}})");
  expect_refused(dir_, "a cycle of presets (b.json -> c.json -> b.json)");
}

// The preset's refusal of learner(name), or "accepted".
std::string learner_refusal(const PresetStore& store, const std::string& name) {
  try {
    (void)store.learner(name, "--algo");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "accepted";
}

// An alias naming itself (or a pair naming each other) recursed without a limit: a crash of
// every command that read the store. A cycle is one line naming the files, however reached.
TEST_F(PresetDir, AliasCyclesAreRefusedNamingTheFiles) {
  write("self.json",
        R"({"name": "self", "summary": "s", "alias": {"preset": "self", "task": "t"}})");
  expect_refused(dir_, "self.json: alias.preset: a cycle of presets (self.json -> self.json)");
  fs::remove(dir_ / "self.json");
  write("p.json", R"({"name": "p", "summary": "s", "alias": {"preset": "q", "task": "t"}})");
  write("q.json", R"({"name": "q", "summary": "s", "alias": {"preset": "p", "task": "t"}})");
  expect_refused(dir_, "q.json: alias.preset: a cycle of presets (p.json -> q.json -> p.json)");
  fs::remove(dir_ / "q.json");
  // extends an alias of itself: the two kinds of step share one resolution.
  write("p.json", R"({"name": "p", "summary": "s", "extends": "q", "provenance": {}})");
  write("q.json", R"({"name": "q", "summary": "s", "alias": {"preset": "p", "task": "t"}})");
  expect_refused(dir_, "a cycle of presets (p.json -> q.json -> p.json)");
}

TEST_F(PresetDir, PresetFilesThatAliasThemselvesAreRefusedNamingTheFiles) {
  const PresetStore store(dir_);
  const fs::path own = dir_ / "own";
  fs::create_directories(own);
  std::ofstream(own / "x.json")
      << R"({"summary": "s", "alias": {"preset": "x.json", "task": "t"}})";
  std::ofstream(own / "y.json")
      << R"({"summary": "s", "alias": {"preset": "z.json", "task": "t"}})";
  std::ofstream(own / "z.json")
      << R"({"summary": "s", "alias": {"preset": "y.json", "task": "t"}})";
  const std::string x = (own / "x.json").string();
  EXPECT_EQ(learner_refusal(store, x),
            x + ": alias.preset: a cycle of presets (" + x + " -> " + x + ")");
  const std::string msg = learner_refusal(store, (own / "y.json").string());
  EXPECT_NE(msg.find("a cycle of presets (" + (own / "y.json").string() + " -> " +
                     (own / "z.json").string() + " -> " + (own / "y.json").string() + ")"),
            std::string::npos)
      << msg;
}

// `alias` restarted the depth count of `extends`: one bound now covers both.
TEST_F(PresetDir, ChainsThroughExtendsAndAliasAreBoundedTogether) {
  // c0 extends c1 ... extends c8, an alias of d0, which extends d1 ... d8, which extends a:
  // 19 presets in one resolution, none of them twice.
  // Built by appending: gcc 12 warns falsely (-Wrestrict) of "literal" + std::string here.
  const auto link = [](const std::string& name, const std::string& parent) {
    std::string text = R"({"summary": "s", "provenance": {}, "name": ")";
    text.append(name).append(R"(", "extends": ")").append(parent).append("\"}");
    return text;
  };
  for (int i = 0; i < 8; ++i) {
    for (const char* kind : {"c", "d"}) {
      const std::string name = kind + std::to_string(i);
      write(name + ".json", link(name, kind + std::to_string(i + 1)));
    }
  }
  write("c8.json", R"({"name": "c8", "summary": "s", "alias": {"preset": "d0", "task": "t"}})");
  write("d8.json", R"({"name": "d8", "summary": "s", "provenance": {}, "extends": "a"})");
  expect_refused(dir_, "presets nest more than 16 deep through extends and alias (c0.json -> ");
}

// A relative path inside a preset is the preset's own folder's, not the working directory's.
TEST_F(PresetDir, ARelativeAliasPathIsFoundBesideThePreset) {
  const PresetStore store(dir_);
  const fs::path own = dir_ / "own";
  fs::create_directories(own);
  std::ofstream(own / "target.json")
      << R"({"summary": "s", "extends": "a", "provenance": {}, "set": {"agent.tau_c": 2.0}})";
  std::ofstream(own / "old.json")
      << R"({"summary": "s", "alias": {"preset": "target.json", "task": "u"}})";
  const LearnerPreset p = store.learner((own / "old.json").string(), "--algo");
  EXPECT_EQ(fs::path(p.alias_preset), own / "target.json");
  EXPECT_EQ(store.learner(p.alias_preset, "--algo").set.at("agent.tau_c"), 2.0);
}

// A task named inside a preset is named as its file's key, not as --task.
TEST_F(PresetDir, AnUnknownTaskInAPresetNamesTheFileAndKey) {
  write("b.json", R"({"name": "b", "extends": "a", "summary": "s", "provenance": {},
                      "tasks": {"moon": {}}})");
  expect_refused(dir_, "b.json: tasks.moon: unknown task 'moon' (t | u)");
}

// A task's default dt outside the range every trial accepts is the task file's error, named
// with its key when the store is read, not a "--dt" the user never gave.
TEST_F(PresetDir, ADefaultDtOutOfRangeNamesTheTaskFileAndKey) {
  write("tasks/v.json",
        R"({"name": "v", "summary": "s", "default_dt": 1e-300, "default_dts": [0.01],
            "default_algo": "a"})");
  expect_refused(dir_, "tasks/v.json: key default_dt: must be in [1e-05, 1] s, got 1e-300");
  write("tasks/v.json",
        R"({"name": "v", "summary": "s", "default_dt": 0.01, "default_dts": [0.01, 2],
            "default_algo": "a"})");
  expect_refused(dir_, "tasks/v.json: key default_dts[1]: must be in [1e-05, 1] s, got 2");
}

// A task's best learners (`best.cac`, `best.any`): read with their evidence; one that does not
// run on the task, an unknown preset or key, or an entry without evidence is the task file's
// error, named with its key.
TEST_F(PresetDir, ATasksBestLearnersAreCheckedAndRead) {
  write("tasks/t.json",
        R"({"name": "t", "summary": "a task", "default_dt": 0.01, "default_dts": [0.01],
            "default_algo": "a", "best": {"cac": {"preset": "a", "evidence": "8/8 [0.68, 1]"}}})");
  const PresetStore store(dir_);
  ASSERT_TRUE(store.task("t").best_cac.has_value());
  EXPECT_EQ(store.task("t").best_cac->preset, "a");
  EXPECT_EQ(store.task("t").best_cac->evidence, "8/8 [0.68, 1]");
  EXPECT_FALSE(store.task("t").best_any.has_value());
  write("b.json", R"({"name": "b", "summary": "runs on u only", "provenance": {},
                      "set": {"agent.actor.learning_rate": 2.0}, "tasks": {"u": {}}})");
  write("tasks/t.json",
        R"({"name": "t", "summary": "a task", "default_dt": 0.01, "default_dts": [0.01],
            "default_algo": "a", "best": {"any": {"preset": "b", "evidence": "e"}}})");
  expect_refused(dir_, "tasks/t.json: best.any.preset: b does not run on task t");
  write("tasks/t.json",
        R"({"name": "t", "summary": "a task", "default_dt": 0.01, "default_dts": [0.01],
            "default_algo": "a", "best": {"any": {"preset": "zz", "evidence": "e"}}})");
  expect_refused(dir_, "tasks/t.json: best.any.preset");
  write("tasks/t.json",
        R"({"name": "t", "summary": "a task", "default_dt": 0.01, "default_dts": [0.01],
            "default_algo": "a", "best": {"fastest": {"preset": "a", "evidence": "e"}}})");
  expect_refused(dir_, "tasks/t.json: best: unknown key 'fastest'");
  write("tasks/t.json",
        R"({"name": "t", "summary": "a task", "default_dt": 0.01, "default_dts": [0.01],
            "default_algo": "a", "best": {"cac": {"preset": "a"}}})");
  expect_refused(dir_, "tasks/t.json: best.cac");
}

// The shipped tasks mark a best learner with its evidence, each a preset that runs there.
TEST(PresetStore, ShippedTasksMarkTheirBestLearners) {
  const PresetStore& store = PresetStore::shipped();
  int marks = 0;
  for (const auto& name : store.task_names()) {
    const TaskDef& t = store.task(name);
    for (const auto* b : {&t.best_cac, &t.best_any}) {
      if (!b->has_value()) continue;
      ++marks;
      EXPECT_FALSE((*b)->evidence.empty()) << name;
      const LearnerPreset p = store.learner((*b)->preset, "test");
      EXPECT_TRUE(p.is_alias() || p.supports(name)) << name << ": " << (*b)->preset;
    }
  }
  EXPECT_GT(marks, 0);
}

TEST_F(PresetDir, AFolderWithoutTasksIsRefusedNamingIt) {
  fs::remove_all(dir_ / "tasks");
  expect_refused(dir_, dir_.string() + ": no tasks/ folder there");
}

TEST_F(PresetDir, AFileWithoutProvenanceIsRefused) {
  write("b.json", R"({"name": "b", "extends": "a", "summary": "s"})");
  expect_refused(dir_, "b.json: missing key 'provenance'");
}

TEST_F(PresetDir, ANameThatDiffersFromTheFileIsRefused) {
  write("b.json", R"({"name": "x", "extends": "a", "summary": "s", "provenance": {}})");
  expect_refused(dir_, "name 'x' differs from the file's name");
}

TEST_F(PresetDir, ATaskSetsTaskKeysOnly) {
  write("tasks/v.json",
        R"({"name": "v", "summary": "s", "default_dt": 0.01, "default_dts": [0.01],
            "default_algo": "a", "set": {"agent.tau_c": 1.0}})");
  expect_refused(dir_, "a task sets task.* keys only");
}

TEST_F(PresetDir, AnAliasNamesAPresetThatRunsOnItsTask) {
  write("old.json", R"({"name": "old", "summary": "s", "alias": {"preset": "a", "task": "u"}})");
  const PresetStore store(dir_);
  const LearnerPreset p = store.learner("old", "--algo");
  EXPECT_TRUE(p.is_alias());
  EXPECT_EQ(p.alias_preset, "a");
  EXPECT_EQ(p.alias_task, "u");
  write("bad.json", R"({"name": "bad", "summary": "s", "alias": {"preset": "a", "task": "w"}})");
  expect_refused(dir_, "bad.json: alias.task: unknown task 'w'");
}

TEST(PresetStore, AnUnknownNamePointsToTheList) {
  try {
    (void)PresetStore::shipped().learner("nosuch", "--algo");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--algo: unknown preset 'nosuch' (`cac presets` lists them; a preset file is a "
              "path ending in .json)");
  }
  try {
    (void)PresetStore::shipped().task("moon");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--task: unknown task 'moon' (" + PresetStore::shipped().task_list(" | ") + ")");
  }
}

TEST(PresetStore, ApplyKeysReadsDottedKeys) {
  TrainConfig cfg;
  apply_keys(cfg, nlohmann::json{{"agent.actor.learning_rate", 7.0}, {"task.observe_cart", true}},
             "here");
  EXPECT_EQ(test::value_of(cfg, "agent.actor.learning_rate"), 7.0);
  EXPECT_TRUE(cfg.task.observe_cart);
}

// The readers remember a configuration's keys by their shape (known_keys, base/params_visit.h):
// the keys listed afresh must be those, on every shipped preset on every task and on every
// configuration one selector change away (the states find_owner searches).
TEST(PresetStore, KeysRememberedByTheirShapeAreTheKeysListed) {
  using params_detail::known_keys;
  using params_detail::list_keys;
  const auto same = [](const TrainConfig& cfg) {
    const std::vector<KeyInfo> fresh = list_keys(cfg);
    const params_detail::KeyList known = known_keys(cfg);
    if (fresh.size() != known->size()) return false;
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      const KeyInfo& a = fresh[i];
      const KeyInfo& b = (*known)[i];
      if (a.key != b.key || a.doc != b.doc || a.role != b.role || a.choices != b.choices ||
          a.value != b.value)
        return false;
    }
    return true;
  };
  const PresetStore& store = PresetStore::shipped();
  std::size_t configs = 0;
  for (const std::string& name : store.learner_names()) {
    const LearnerPreset p = store.learner(name, "test");
    if (p.is_alias()) continue;
    for (const std::string& task : p.task_names()) {
      const TrainConfig cfg = preset(name, task);
      EXPECT_TRUE(same(cfg)) << name << " on " << task;
      ++configs;
      for (const KeyInfo& sel : list_keys(cfg)) {
        if (sel.role != KeyRole::Selector) continue;
        for (const std::string& value : sel.choices) {
          TrainConfig t = cfg;
          if (!params_detail::set_key(t, SetRequest{sel.key, sel.key, value, nullptr})) continue;
          EXPECT_TRUE(same(t)) << name << " on " << task << " with " << sel.key << "=" << value;
          ++configs;
        }
      }
    }
  }
  EXPECT_GT(configs, 100U);
}

// find_owner remembers its answers by the configuration's shape and the key: a remembered
// answer must be the one a fresh search gives, for keys a configuration lacks that one
// selector change brings (asked twice, so the second answer comes from memory).
TEST(PresetStore, OwnersRememberedByShapeAreTheOwnersSearched) {
  using params_detail::find_owner;
  using params_detail::find_owner_searched;
  using params_detail::list_keys;
  const PresetStore& store = PresetStore::shipped();
  std::size_t asked = 0;
  for (const std::string& name : store.learner_names()) {
    const LearnerPreset p = store.learner(name, "test");
    if (p.is_alias()) continue;
    const TrainConfig cfg = preset(name, p.task_names().front());
    const std::vector<KeyInfo> have = list_keys(cfg);
    for (const KeyInfo& sel : have) {
      if (sel.role != KeyRole::Selector) continue;
      for (const std::string& value : sel.choices) {
        TrainConfig t = cfg;
        if (!params_detail::set_key(t, SetRequest{sel.key, sel.key, value, nullptr})) continue;
        int taken = 0;
        for (const KeyInfo& k : list_keys(t)) {
          if (taken == 2 || params_detail::find_key(have, k.key) != nullptr) continue;
          ++taken;
          const auto fresh = find_owner_searched(cfg, k.key);
          for (int round = 0; round < 2; ++round) {
            const auto known = find_owner(cfg, k.key);
            ASSERT_EQ(fresh.has_value(), known.has_value()) << name << " " << k.key;
            if (!fresh) continue;
            EXPECT_EQ(fresh->path, known->path) << name << " " << k.key;
            EXPECT_EQ(fresh->current, known->current) << name << " " << k.key;
            EXPECT_EQ(fresh->info.key, known->info.key) << name << " " << k.key;
          }
          ++asked;
        }
      }
    }
  }
  EXPECT_GT(asked, 50U);
}

}  // namespace
}  // namespace cac::tasks
