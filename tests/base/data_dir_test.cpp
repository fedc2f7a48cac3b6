// Tests of base/data_dir.h: the installed layouts (binary, Python module) on scratch prefixes,
// the source-tree fallback, the error naming both places, and the build tree's answer.
#include "cac/base/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac {
namespace {

namespace fs = std::filesystem;

class DataDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("cac_data_dir_test_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // An empty file at root_/rel (parents made): a stand-in for an installed binary or module.
  fs::path touch(const fs::path& rel) {
    const fs::path p = root_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p).put('\n');
    return p;
  }

  fs::path root_;
};

TEST_F(DataDir, InstalledBinaryFindsShareBesideBin) {
  const fs::path exe = touch("prefix/bin/cac");
  fs::create_directories(root_ / "prefix/share/cac");
  EXPECT_EQ(find_data_dir(exe, root_ / "no-source"), root_ / "prefix/share/cac");
}

TEST_F(DataDir, InstalledPythonModuleFindsSharePrefixFourLevelsUp) {
  const fs::path so = touch("prefix/lib/python3/dist-packages/cac/_cac.so");
  fs::create_directories(root_ / "prefix/share/cac");
  EXPECT_EQ(find_data_dir(so, root_ / "no-source"), root_ / "prefix/share/cac");
}

TEST_F(DataDir, SearchStopsAtTheDepthLimit) {
  // One level deeper than an installed module: the prefix is out of reach, so the source wins.
  const fs::path so = touch("prefix/a/lib/python3/dist-packages/cac/_cac.so");
  fs::create_directories(root_ / "prefix/share/cac");
  fs::create_directories(root_ / "src");
  EXPECT_EQ(find_data_dir(so, root_ / "src"), root_ / "src");
}

TEST_F(DataDir, NearestShareWins) {
  const fs::path so = touch("outer/lib/python3/dist-packages/cac/_cac.so");
  fs::create_directories(root_ / "outer/share/cac");
  fs::create_directories(root_ / "outer/lib/share/cac");
  EXPECT_EQ(find_data_dir(so, ""), root_ / "outer/lib/share/cac");
}

TEST_F(DataDir, BuildTreeFallsBackToSource) {
  const fs::path exe = touch("build/apps/cac");
  fs::create_directories(root_ / "src");
  EXPECT_EQ(find_data_dir(exe, root_ / "src"), root_ / "src");
}

TEST_F(DataDir, NeitherIsAnErrorNamingBoth) {
  const fs::path exe = touch("prefix/bin/cac");
  try {
    find_data_dir(exe, root_ / "no-source");
    FAIL() << "expected RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((root_ / "prefix/bin").string()), std::string::npos) << what;
    EXPECT_NE(what.find((root_ / "no-source").string()), std::string::npos) << what;
  }
}

TEST(DataDirOfThisBuild, IsTheSourceTree) {
  // This test binary lives in the build tree, where no share/cac is installed; the source tree
  // is two levels above the test data folder (tests/data).
  const fs::path source = fs::path(CAC_TEST_DATA_DIR).parent_path().parent_path();
  EXPECT_EQ(fs::canonical(data_dir()), fs::canonical(source));
}

// CAC_DATA_DIR is the user's setting: a bad one is bad input (exit 2) naming the variable, not a
// raw filesystem error.
TEST_F(DataDir, ABadDataDirVariableIsNamed) {
  const auto refusal = [](const fs::path& value) {
    ::setenv("CAC_DATA_DIR", value.c_str(), 1);
    std::string what = "accepted";
    try {
      (void)data_dir();
    } catch (const UsageError& e) {
      what = e.what();
    }
    ::unsetenv("CAC_DATA_DIR");
    return what;
  };
  const std::string var = "CAC_DATA_DIR=" + root_.string();
  EXPECT_EQ(refusal(root_ / "missing"), var + "/missing: no such folder");
  touch("file");
  EXPECT_EQ(refusal(root_ / "file"), var + "/file: not a folder");
  EXPECT_EQ(refusal(root_), var + ": no presets/ folder there");
  fs::create_directories(root_ / "presets");
  EXPECT_EQ(refusal(root_), var + ": no presets/tasks/ folder there");
  fs::create_directories(root_ / "presets/tasks");
  EXPECT_EQ(refusal(root_), "accepted");
}
}  // namespace
}  // namespace cac
