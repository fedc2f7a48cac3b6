// Tests of tasks/sweep/sweep_lock.cpp: one lock per directory, and the stale-temp cleanup.
#include "tasks/sweep/sweep_lock.h"

#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "base/fileio.h"
#include "tests/tasks/sweep/sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

TEST_F(SweepDir, ASecondLockOnTheSameDirIsRefusedUntilTheFirstEnds) {
  fs::create_directories(dir("d"));
  {
    const DirLock first(dir("d"));
    try {
      const DirLock second(dir("d"));
      FAIL() << "expected UsageError";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("another cac sweep is running there"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(DirLock again(dir("d")));
}

TEST_F(SweepDir, StaleTempsOfOurFilesAreRemovedOthersKept) {
  fs::create_directories(dir("d"));
  for (const char* name :
       {"trials.csv.tmp.12.3", "summary.md.tmp.1.1", "notes.txt.tmp.1.1", "trials.csv"}) {
    write_file_atomic(dir("d") / name, "x");
  }
  remove_stale_temps(dir("d"), {"trials.csv", "summary.md"});
  EXPECT_FALSE(fs::exists(dir("d") / "trials.csv.tmp.12.3"));
  EXPECT_FALSE(fs::exists(dir("d") / "summary.md.tmp.1.1"));
  EXPECT_TRUE(fs::exists(dir("d") / "notes.txt.tmp.1.1"));
  EXPECT_TRUE(fs::exists(dir("d") / "trials.csv"));
}

}  // namespace
}  // namespace cac::tasks
