// Tests of base/subprocess.h on the shell utilities every Debian machine has.
#include "cac/base/subprocess.h"

#include <string>

#include <gtest/gtest.h>

namespace cac {
namespace {

TEST(Subprocess, FindsExecutablesOnPath) {
  EXPECT_TRUE(executable_on_path("sh"));
  EXPECT_FALSE(executable_on_path("no-such-program-cac"));
  EXPECT_FALSE(executable_on_path(""));
}

TEST(Subprocess, ReportsExitCodeAndLastStderrLine) {
  const ProcessExit ok = run_process({"sh", "-c", "exit 0"});
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.reason, "");
  const ProcessExit bad = run_process({"sh", "-c", "echo first >&2; echo second >&2; exit 3"});
  EXPECT_TRUE(bad.started);
  EXPECT_TRUE(bad.exited);
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_EQ(bad.reason, "exit 3: second");
}

TEST(Subprocess, ReportsSignalsAndSpawnFailures) {
  const ProcessExit killed = run_process({"sh", "-c", "kill -9 $$"});
  EXPECT_FALSE(killed.exited);
  EXPECT_EQ(killed.signal, 9);
  const ProcessExit missing = run_process({"no-such-program-cac"});
  EXPECT_FALSE(missing.started);
  EXPECT_FALSE(missing.reason.empty());
}

TEST(Subprocess, FeedsStdinWhileDrainingStderr) {
  // The child echoes stdin to stderr: 4 MB through both pipes would deadlock a naive parent.
  Subprocess p({"sh", "-c", "cat >&2"}, Subprocess::Stdin::Pipe);
  ASSERT_TRUE(p.running());
  const std::string chunk(4096, 'x');
  for (int i = 0; i < 1024; ++i) ASSERT_TRUE(p.write_stdin(chunk.data(), chunk.size()));
  const ProcessExit e = p.wait();
  EXPECT_TRUE(e.ok());
  EXPECT_EQ(e.stderr_tail.size(), 64U * 1024U);
}

TEST(Subprocess, WriteAfterChildExitFailsWithoutSignal) {
  Subprocess p({"sh", "-c", "exit 5"}, Subprocess::Stdin::Pipe);
  const std::string chunk(1 << 16, 'x');
  bool failed = false;
  for (int i = 0; i < 100 && !failed; ++i) failed = !p.write_stdin(chunk.data(), chunk.size());
  EXPECT_TRUE(failed);
  EXPECT_EQ(p.wait().exit_code, 5);
}

TEST(Subprocess, CapturesStdoutWholeWhileFeedingStdin) {
  // 4 MB in through stdin and out through stdout (a plot is drawn so): neither pipe may block.
  Subprocess p({"cat"}, Subprocess::Stdin::Pipe, Subprocess::Stdout::Capture);
  ASSERT_TRUE(p.running());
  std::string sent;
  for (int i = 0; i < 1024; ++i) sent += std::string(4096, static_cast<char>('a' + i % 26));
  ASSERT_TRUE(p.write_stdin(sent.data(), sent.size()));
  const ProcessExit e = p.wait();
  EXPECT_TRUE(e.ok());
  EXPECT_FALSE(e.stdout_overflow);
  EXPECT_EQ(e.stdout_data, sent);
}

TEST(Subprocess, ArgumentsAreNeverParsedByAShell) {
  // A hostile argument reaches the program as one argument, byte for byte.
  const std::string hostile = "x'; touch /tmp/cac_never_$$; `id` $(id) \n\"";
  Subprocess p({"printf", "%s", hostile}, Subprocess::Stdin::Null, Subprocess::Stdout::Capture);
  const ProcessExit e = p.wait();
  EXPECT_TRUE(e.ok());
  EXPECT_EQ(e.stdout_data, hostile);
}

TEST(LastLine, SkipsTrailingNewlines) {
  EXPECT_EQ(last_line("a\nb\n\n"), "b");
  EXPECT_EQ(last_line("only"), "only");
  EXPECT_EQ(last_line(""), "");
}

}  // namespace
}  // namespace cac
