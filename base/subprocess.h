// Child processes (gnuplot, ffmpeg) without a shell: posix_spawnp of an argument vector (no
// string is ever parsed as a command line), stdout to /dev/null or captured whole (a plot
// gnuplot draws to its stdout), stderr captured (its last part, for a one-line reason on
// failure), and stdin either /dev/null or a pipe the parent writes (a gnuplot script, raw video
// frames to ffmpeg). Nothing here throws for a child that fails: the caller decides what a
// failure means.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

namespace cac {

// True if `name` is an executable file in one of PATH's directories.
bool executable_on_path(std::string_view name);

// How a child ended.
struct ProcessExit {
  bool started = false;     // false: spawning failed (reason says why), nothing ran
  int exit_code = -1;       // valid when exited
  bool exited = false;      // true: ended by exit(); false: by a signal (or never started)
  int signal = 0;           // the terminating signal when !exited
  std::string stderr_tail;  // the last part of what the child wrote to stderr
  std::string stdout_data;  // all it wrote to stdout (Stdout::Capture), at most kMaxCapturedStdout
  bool stdout_overflow = false;  // it wrote more: stdout_data is incomplete
  std::string reason;            // one line: "" on exit 0, else "exit 3: <last stderr line>" etc.
  bool ok() const { return started && exited && exit_code == 0; }
};

// Bytes of a child's stdout Stdout::Capture keeps (a plot is well under a megabyte).
inline constexpr std::size_t kMaxCapturedStdout = std::size_t{64} << 20;

class Subprocess {
 public:
  enum class Stdin { Null, Pipe };
  enum class Stdout { Null, Capture };

  // Starts argv[0] looked up on PATH. On a spawn failure the object is not running() and
  // wait() returns started = false with the reason.
  Subprocess(const std::vector<std::string>& argv, Stdin stdin_mode,
             Stdout stdout_mode = Stdout::Null);
  ~Subprocess();  // closes stdin and waits, if the caller did not
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  bool running() const { return pid_ > 0; }
  // Writes all of `data` to the child's stdin (Stdin::Pipe only). False if the child closed
  // its end (it exited or failed); wait() then says why.
  bool write_stdin(const void* data, std::size_t size);
  // Closes stdin (end of input), waits for the child and the stderr reader. Call once.
  ProcessExit wait();

 private:
  int pid_ = -1;
  int stdin_fd_ = -1;
  int stderr_fd_ = -1;
  int stdout_fd_ = -1;
  std::string spawn_error_;
  std::string captured_;
  std::string stdout_;
  bool stdout_overflow_ = false;
  std::thread reader_;
  std::thread stdout_reader_;
  bool waited_ = false;
};

// Runs argv to completion with stdin from /dev/null.
ProcessExit run_process(const std::vector<std::string>& argv);

// The last non-empty line of `text` (for one-line error reasons).
std::string last_line(std::string_view text);

}  // namespace cac
