// Tests of base/output.h: the one output rule of a path a flag names (never an input, an existing
// file only with --overwrite, a device or FIFO as a stream, a link written through), and the
// suite's temporary names.
#include "cac/base/output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <iterator>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/fileio.h"

namespace cac {
namespace {

namespace fs = std::filesystem;

class Output : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cac_output_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path at(const std::string& name) const { return dir_ / name; }

  static std::string text_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  }
  // No file of the suite's temporary names left in the folder.
  bool no_temps() const {
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().filename().string().find(".tmp.") != std::string::npos) return false;
    }
    return true;
  }

  fs::path dir_;
};

bool is_char_device(const char* path) {
  struct stat st {};
  return ::lstat(path, &st) == 0 && S_ISCHR(st.st_mode);
}

TEST_F(Output, ANewFileIsCreatedWithItsFolders) {
  write_output("--csv", at("a/b/new.csv"), "x,y\n", false);
  EXPECT_EQ(text_of(at("a/b/new.csv")), "x,y\n");
  EXPECT_TRUE(no_temps());
}

TEST_F(Output, AnExistingFileNeedsOverwrite) {
  write_file_atomic(at("old.csv"), "old\n");
  const std::string m = message_of([&] { write_output("--csv", at("old.csv"), "new\n", false); });
  EXPECT_NE(m.find("--csv " + at("old.csv").string() + ": exists; --overwrite replaces it"),
            std::string::npos)
      << m;
  EXPECT_EQ(text_of(at("old.csv")), "old\n");
  EXPECT_THROW(output_target("--csv", at("old.csv"), false), UsageError);
  write_output("--csv", at("old.csv"), "new\n", true);
  EXPECT_EQ(text_of(at("old.csv")), "new\n");
}

TEST_F(Output, AnInputIsNeverAnOutputHoweverItIsNamed) {
  write_file_atomic(at("trials.csv"), "rows\n");
  EXPECT_EQ(read_file(at("trials.csv")), "rows\n");  // now one of this run's inputs
  fs::create_symlink(at("trials.csv"), at("link.csv"));
  fs::create_hard_link(at("trials.csv"), at("hard.csv"));
  for (const fs::path& p :
       {at("trials.csv"), at("link.csv"), at("hard.csv"), dir_ / "." / "trials.csv"}) {
    const std::string m = message_of([&] { write_output("--csv", p, "table\n", true); });
    EXPECT_NE(m.find("is one of this run's inputs"), std::string::npos) << p << ": " << m;
  }
  EXPECT_EQ(text_of(at("trials.csv")), "rows\n");
  ASSERT_TRUE(recorded_input(at("hard.csv")).has_value());
  EXPECT_FALSE(recorded_input(at("nothing.csv")).has_value());
}

TEST_F(Output, ALinkIsWrittenThroughToItsTargetNeverReplaced) {
  write_file_atomic(at("target.csv"), "old\n");
  fs::create_symlink("target.csv", at("link.csv"));
  EXPECT_THROW(write_output("--csv", at("link.csv"), "new\n", false), UsageError);
  write_output("--csv", at("link.csv"), "new\n", true);
  EXPECT_TRUE(fs::is_symlink(at("link.csv")));
  EXPECT_EQ(text_of(at("target.csv")), "new\n");
  EXPECT_TRUE(no_temps());
}

TEST_F(Output, ALinkToNothingAndAFolderAreRefused) {
  fs::create_symlink(at("missing/file.csv"), at("dangling.csv"));
  const std::string m = message_of([&] { write_output("--csv", at("dangling.csv"), "x", true); });
  EXPECT_NE(m.find("a symbolic link to nothing"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(at("missing")));
  EXPECT_TRUE(fs::is_symlink(at("dangling.csv")));
  fs::create_directories(at("folder"));
  EXPECT_NE(message_of([&] { write_output("--csv", at("folder"), "x", true); }).find("is a folder"),
            std::string::npos);
  EXPECT_NE(message_of([&] { write_output("--csv", "", "x", true); }).find("--csv: empty path"),
            std::string::npos);
  // A path under a regular file cannot be created: refused up front.
  write_file_atomic(at("plain"), "x");
  EXPECT_THROW(output_target("--csv", at("plain/sub.csv"), true), UsageError);
}

TEST_F(Output, AFifoIsAStreamAndStaysAFifo) {
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  EXPECT_EQ(output_target("--csv", at("fifo"), false).kind, OutputKind::Stream);
  // Nobody reads it: refused at once (exit 1), never a hang.
  const auto t0 = std::chrono::steady_clock::now();
  const std::string m = message_of([&] { write_output("--csv", at("fifo"), "x\n", false); });
  EXPECT_NE(m.find("a FIFO that nobody reads"), std::string::npos) << m;
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  // A reader gets every byte, more than a pipe's buffer.
  const std::string big(1 << 20, 'z');
  auto reader = std::async(std::launch::async, [&] { return text_of(at("fifo")); });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the reader opens first
  write_output("--csv", at("fifo"), big, false);
  EXPECT_EQ(reader.get(), big);
  struct stat st {};
  ASSERT_EQ(::lstat(at("fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(Output, DevicesAreWrittenThroughNeverReplaced) {
  EXPECT_EQ(output_target("--csv", "/dev/null", false).kind, OutputKind::Stream);
  write_output("--csv", "/dev/null", "x\n", false);
  const std::string m = message_of([] { write_output("--csv", "/dev/full", "x\n", false); });
  EXPECT_NE(m.find("cannot write --csv /dev/full: No space left on device"), std::string::npos)
      << m;
  EXPECT_THROW(write_output("--csv", "/dev/full", "x\n", false), RuntimeFailure);
  EXPECT_TRUE(is_char_device("/dev/null"));
  EXPECT_TRUE(is_char_device("/dev/full"));
}

TEST_F(Output, StdoutHoweverNamedIsThisProcesssStdout) {
  // Whatever stdout is here (a pipe, a file, a terminal), /dev/stdout names it: written to
  // descriptor 1, never opened anew or renamed over (which would replace /dev/stdout itself).
  struct stat st {};
  if (::fstat(STDOUT_FILENO, &st) != 0) GTEST_SKIP() << "no stdout";
  const OutputTarget t = output_target("--csv", "/dev/stdout", false);
  EXPECT_EQ(t.kind, OutputKind::StdStream);
  EXPECT_EQ(t.fd, STDOUT_FILENO);
  write_output("--csv", "/dev/stdout", "", false);
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST_F(Output, AnotherProgramsTempFileIsCommittedByTheRule) {
  const fs::path tmp = output_temp_path("--video", at("v.mp4"), false);
  EXPECT_EQ(tmp.parent_path(), dir_);
  write_file_atomic(tmp, "video");
  commit_output("--video", at("v.mp4"), tmp, false);
  EXPECT_EQ(text_of(at("v.mp4")), "video");
  EXPECT_FALSE(fs::exists(tmp));
  // Into a stream: copied, and the temporary file (in the system's folder) removed.
  const fs::path stream_tmp = output_temp_path("--video", "/dev/null", false);
  write_file_atomic(stream_tmp, "video");
  commit_output("--video", "/dev/null", stream_tmp, false);
  EXPECT_FALSE(fs::exists(stream_tmp));
  EXPECT_TRUE(is_char_device("/dev/null"));
  // Refused at commit (the file appeared meanwhile): the temporary file goes too.
  const fs::path late = output_temp_path("--video", at("w.mp4"), false);
  write_file_atomic(late, "video");
  write_file_atomic(at("w.mp4"), "someone's");
  EXPECT_THROW(commit_output("--video", at("w.mp4"), late, false), UsageError);
  EXPECT_FALSE(fs::exists(late));
  EXPECT_EQ(text_of(at("w.mp4")), "someone's");
}

TEST(TempNames, TheSuitesOwnFormsOnly) {
  long pid = 0;
  EXPECT_TRUE(is_temp_name("trials.csv.tmp.123.4", "trials.csv", &pid));
  EXPECT_EQ(pid, 123);
  EXPECT_TRUE(is_temp_name("v.mp4.tmp.77", "v.mp4"));
  EXPECT_TRUE(is_temp_name("fig2.png.tmp.9.png", "fig2.png"));
  EXPECT_TRUE(is_temp_name("fig2.png.tmp.9.gp", "fig2.png"));
  EXPECT_TRUE(is_temp_name("frame_00001.png.tmp.5.6", "frame_*"));
  for (const char* other :
       {"trials.csv", "trials.csv.tmp.", "trials.csv.tmp.x", "trials.csv.tmp.1.",
        "trials.csv.tmp.1.2.3", "trials.csv.tmp.-1", "xtrials.csv.tmp.1", "trials.csv.tmp.1.sh",
        "trials.csv.tmp.12345678901"}) {
    EXPECT_FALSE(is_temp_name(other, "trials.csv")) << other;
  }
  EXPECT_FALSE(is_temp_name("frame_.tmp.1", "frame_*"));
  EXPECT_FALSE(is_temp_name("episode.csv.tmp.1.1", "frame_*"));
  EXPECT_NE(temp_path_for("a"), temp_path_for("a"));
  EXPECT_TRUE(is_temp_name(temp_path_for("a").string(), "a"));
}

TEST_F(Output, ADeadWritersTempsGoALiveOnesStay) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a pid that no longer exists
  const std::string dead = "v.mp4.tmp." + std::to_string(child);
  const std::string alive = "v.mp4.tmp." + std::to_string(::getpid()) + ".0";
  for (const std::string& n :
       {dead, dead + ".3", alive, std::string("v.mp4.tmp.notes"), std::string("other.mp4.tmp.1")}) {
    write_file_atomic(at(n), "x");
  }
  remove_dead_temps(at("v.mp4"));
  EXPECT_FALSE(fs::exists(at(dead)));
  EXPECT_FALSE(fs::exists(at(dead + ".3")));
  EXPECT_TRUE(fs::exists(at(alive)));
  EXPECT_TRUE(fs::exists(at("v.mp4.tmp.notes")));
  EXPECT_TRUE(fs::exists(at("other.mp4.tmp.1")));
}

TEST_F(Output, TheFolderWriterReplacesOnlyRegularFiles) {
  // write_file_atomic writes an output folder's own names: a link or FIFO under such a name (a
  // shared folder may hold anything) is refused, its target untouched.
  write_file_atomic(at("elsewhere.txt"), "precious\n");
  fs::create_symlink(at("elsewhere.txt"), at("summary.md"));
  const std::string m = message_of([&] { write_file_atomic(at("summary.md"), "table\n"); });
  EXPECT_NE(m.find("summary.md: is a symbolic link"), std::string::npos) << m;
  EXPECT_EQ(text_of(at("elsewhere.txt")), "precious\n");
  EXPECT_TRUE(fs::is_symlink(at("summary.md")));
  ASSERT_EQ(::mkfifo(at("trials.csv").c_str(), 0600), 0);
  EXPECT_THROW(write_file_atomic(at("trials.csv"), "x"), UsageError);
  EXPECT_TRUE(no_temps());
}

}  // namespace
}  // namespace cac
