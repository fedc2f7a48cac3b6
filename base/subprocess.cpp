// Subprocess and friends (see subprocess.h).
#include "cac/base/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace cac {

namespace {

constexpr std::size_t kMaxCapturedStderr = std::size_t{64} * 1024;  // the last lines matter

struct SpawnActions {
  posix_spawn_file_actions_t actions{};
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
};

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

bool executable_on_path(std::string_view name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr || name.empty()) return false;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty()) {
      const std::filesystem::path p = std::filesystem::path(dir) / name;
      if (::access(p.c_str(), X_OK) == 0) return true;
    }
    if (colon == std::string_view::npos) return false;
    rest.remove_prefix(colon + 1);
  }
}

std::string last_line(std::string_view text) {
  std::size_t end = text.size();
  while (end > 0 && (text[end - 1] == '\n' || text[end - 1] == '\r')) --end;
  const std::size_t nl = end == 0 ? std::string_view::npos : text.rfind('\n', end - 1);
  const std::size_t start = nl == std::string_view::npos ? 0 : nl + 1;
  return std::string(text.substr(start, end - start));
}

Subprocess::Subprocess(const std::vector<std::string>& argv, Stdin stdin_mode, Stdout stdout_mode) {
  if (argv.empty()) {
    spawn_error_ = "no program given";
    return;
  }
  // A child that exits early must not kill us with SIGPIPE while we write its stdin.
  if (stdin_mode == Stdin::Pipe) std::signal(SIGPIPE, SIG_IGN);
  int err_pipe[2] = {-1, -1};
  int in_pipe[2] = {-1, -1};
  int out_pipe[2] = {-1, -1};
  if (::pipe2(err_pipe, O_CLOEXEC) != 0 ||
      (stdin_mode == Stdin::Pipe && ::pipe2(in_pipe, O_CLOEXEC) != 0) ||
      (stdout_mode == Stdout::Capture && ::pipe2(out_pipe, O_CLOEXEC) != 0)) {
    spawn_error_ = std::string("pipe failed: ") + std::strerror(errno);
    for (int* fd :
         {&err_pipe[0], &err_pipe[1], &in_pipe[0], &in_pipe[1], &out_pipe[0], &out_pipe[1]}) {
      close_fd(*fd);
    }
    return;
  }
  SpawnActions sa;
  if (stdin_mode == Stdin::Pipe) {
    posix_spawn_file_actions_adddup2(&sa.actions, in_pipe[0], STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&sa.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  if (stdout_mode == Stdout::Capture) {
    posix_spawn_file_actions_adddup2(&sa.actions, out_pipe[1], STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&sa.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_adddup2(&sa.actions, err_pipe[1], STDERR_FILENO);
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  cargv.reserve(args.size() + 1);
  for (auto& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, cargv[0], &sa.actions, nullptr, cargv.data(), environ);
  close_fd(err_pipe[1]);
  close_fd(in_pipe[0]);
  close_fd(out_pipe[1]);
  if (rc != 0) {
    spawn_error_ = std::strerror(rc);
    close_fd(err_pipe[0]);
    close_fd(in_pipe[1]);
    close_fd(out_pipe[0]);
    return;
  }
  pid_ = pid;
  stdin_fd_ = in_pipe[1];
  stderr_fd_ = err_pipe[0];
  stdout_fd_ = out_pipe[0];
  if (stdout_fd_ >= 0) {
    // Its own thread: a child blocked on a full stdout pipe would never read its stdin.
    stdout_reader_ = std::thread([this] {
      std::array<char, 4096> buf{};
      while (true) {
        const ssize_t n = ::read(stdout_fd_, buf.data(), buf.size());
        if (n > 0) {
          const auto got = static_cast<std::size_t>(n);
          if (stdout_.size() + got > kMaxCapturedStdout) {
            stdout_overflow_ = true;  // keep draining, so the child is never blocked
          } else {
            stdout_.append(buf.data(), got);
          }
          continue;
        }
        if (n < 0 && errno == EINTR) continue;
        break;
      }
    });
  }
  // Drain stderr on a thread, so a chatty child never blocks while we feed its stdin.
  reader_ = std::thread([this] {
    std::array<char, 4096> buf{};
    while (true) {
      const ssize_t n = ::read(stderr_fd_, buf.data(), buf.size());
      if (n > 0) {
        captured_.append(buf.data(), static_cast<std::size_t>(n));
        if (captured_.size() > 2 * kMaxCapturedStderr) {
          captured_.erase(0, captured_.size() - kMaxCapturedStderr);
        }
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      break;
    }
  });
}

Subprocess::~Subprocess() {
  if (!waited_) wait();
}

bool Subprocess::write_stdin(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(stdin_fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;  // EPIPE: the child is gone; wait() tells why
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

ProcessExit Subprocess::wait() {
  ProcessExit out;
  if (waited_) return out;
  waited_ = true;
  close_fd(stdin_fd_);
  if (pid_ <= 0) {
    out.reason = "cannot start: " + spawn_error_;
    return out;
  }
  out.started = true;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (reader_.joinable()) reader_.join();
  if (stdout_reader_.joinable()) stdout_reader_.join();
  close_fd(stderr_fd_);
  close_fd(stdout_fd_);
  out.stdout_data = std::move(stdout_);
  out.stdout_overflow = stdout_overflow_;
  out.stderr_tail = captured_.size() > kMaxCapturedStderr
                        ? captured_.substr(captured_.size() - kMaxCapturedStderr)
                        : captured_;
  out.exited = WIFEXITED(status);
  if (out.exited) {
    out.exit_code = WEXITSTATUS(status);
  } else {
    out.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }
  if (!out.ok()) {
    const std::string why = out.exited ? "exit " + std::to_string(out.exit_code)
                                       : "signal " + std::to_string(out.signal);
    const std::string line = last_line(out.stderr_tail);
    out.reason = why + (line.empty() ? "" : ": " + line);
  }
  return out;
}

ProcessExit run_process(const std::vector<std::string>& argv) {
  Subprocess p(argv, Subprocess::Stdin::Null);
  return p.wait();
}

}  // namespace cac
