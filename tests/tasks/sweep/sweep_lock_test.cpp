// Tests of tasks/sweep/sweep_lock.cpp: one lock per directory, and the stale-temp cleanup.
#include "cac/tasks/sweep/sweep_lock.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "sweep_fixture.h"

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
      // The holder wrote its command and pid into the lock: the message names it.
      const std::string pid = std::to_string(::getpid());
      EXPECT_NE(std::string(e.what()).find("another cac sweep (pid " + pid + ") holds its lock"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(DirLock again(dir("d")));
}

// The message of a refused lock for `dir` while `holder` holds it.
std::string refusal(const fs::path& dir, std::string_view holder) {
  const DirLock first(dir, holder);
  try {
    const DirLock second(dir);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "no refusal";
}

TEST_F(SweepDir, TheRefusalNamesTheCommandThatHoldsTheLock) {
  fs::create_directories(dir("d"));
  const std::string pid = std::to_string(::getpid());
  EXPECT_NE(refusal(dir("d"), "train").find("another cac train (pid " + pid + ") holds its lock"),
            std::string::npos);
  EXPECT_NE(refusal(dir("d"), "render").find("another cac render (pid " + pid + ")"),
            std::string::npos);
}

TEST_F(SweepDir, ALockFileOfUnknownContentGivesTheGeneralRefusal) {
  // The lock file is input like any other: only "COMMAND PID" of a real command is quoted.
  fs::create_directories(dir("d"));
  for (const std::string bad : {"rm -rf / 1", "train\x1b[2J 12", "train 12x", "", "sweep"}) {
    { std::ofstream(dir("d") / ".sweep.lock") << bad; }
    // A DirLock rewrites the file when it takes the lock: hold it through a second descriptor.
    const int fd = ::open((dir("d") / ".sweep.lock").c_str(), O_RDWR);  // NOLINT
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
    try {
      const DirLock second(dir("d"));
      ADD_FAILURE() << "expected UsageError";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(
                    "another cac run (sweep, train, render, cues or validate) holds its lock"),
                std::string::npos)
          << e.what();
    }
    ::close(fd);
  }
}

TEST_F(SweepDir, ALockThatIsALinkIsRefusedAndItsTargetNeverCreated) {
  fs::create_directories(dir("d"));
  fs::create_symlink(dir("elsewhere"), dir("d") / ".sweep.lock");
  EXPECT_THROW(DirLock lock(dir("d")), UsageError);
  EXPECT_FALSE(fs::exists(dir("elsewhere")));
  fs::remove(dir("d") / ".sweep.lock");
  fs::create_symlink(dir("d") / "x", dir("d") / ".sweep.lock");  // dangling, in the folder
  EXPECT_THROW(DirLock lock(dir("d")), UsageError);
  EXPECT_FALSE(fs::exists(dir("d") / "x"));
}

TEST_F(SweepDir, ALockThatIsAnotherFileIsNeverRewritten) {
  // A hard link to another file, or a file of other content: the holder's rewrite would
  // truncate it.
  fs::create_directories(dir("d"));
  write_file_atomic(dir("precious"), "root:x:0:0\n");
  fs::create_hard_link(dir("precious"), dir("d") / ".sweep.lock");
  EXPECT_THROW(DirLock lock(dir("d")), UsageError);
  fs::remove(dir("d") / ".sweep.lock");
  write_file_atomic(dir("d") / ".sweep.lock", std::string(1000, 'x'));
  EXPECT_THROW(DirLock lock(dir("d")), UsageError);
  EXPECT_EQ(read_file(dir("precious")), "root:x:0:0\n");
  EXPECT_EQ(fs::file_size(dir("d") / ".sweep.lock"), 1000U);
  // 0.2.0's lock files are empty: taken as before.
  fs::remove(dir("d") / ".sweep.lock");
  write_file_atomic(dir("d") / ".sweep.lock", "");
  EXPECT_NO_THROW(DirLock lock(dir("d")));
}

TEST_F(SweepDir, ALockThatIsAFifoOrFolderIsRefusedWithoutBlocking) {
  fs::create_directories(dir("d"));
  ASSERT_EQ(::mkfifo((dir("d") / ".sweep.lock").c_str(), 0600), 0);
  EXPECT_THROW(DirLock lock(dir("d")), UsageError);
  fs::remove(dir("d") / ".sweep.lock");
  fs::create_directories(dir("d") / ".sweep.lock");
  EXPECT_THROW(DirLock lock(dir("d")), UsageError);
}

TEST_F(SweepDir, StaleTempsOfOurFilesAreRemovedOthersKept) {
  fs::create_directories(dir("d"));
  for (const char* name : {"trials.csv.tmp.12.3", "summary.md.tmp.1.1", "notes.txt.tmp.1.1",
                           "trials.csv", "fig2.png.tmp.77.png", "fig2.png.tmp.77.gp",
                           "trials.csv.tmp.mine", "trials.csv.tmp.1.x", "trials.csv.tmp."}) {
    write_file_atomic(dir("d") / name, "x");
  }
  remove_stale_temps(dir("d"), {"trials.csv", "summary.md", "fig2.png"});
  // The suite's own temporary names (and those of earlier versions' plots) go.
  for (const char* gone :
       {"trials.csv.tmp.12.3", "summary.md.tmp.1.1", "fig2.png.tmp.77.png", "fig2.png.tmp.77.gp"}) {
    EXPECT_FALSE(fs::exists(dir("d") / gone)) << gone;
  }
  // Anything else stays, even when it looks like one.
  for (const char* kept : {"notes.txt.tmp.1.1", "trials.csv", "trials.csv.tmp.mine",
                           "trials.csv.tmp.1.x", "trials.csv.tmp."}) {
    EXPECT_TRUE(fs::exists(dir("d") / kept)) << kept;
  }
}

}  // namespace
}  // namespace cac::tasks
