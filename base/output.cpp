// The output rule, the run's inputs and the temporary names (see output.h).
#include "cac/base/output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <mutex>
#include <system_error>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"

namespace cac {

namespace {

constexpr std::string_view kTempMarker = ".tmp.";

struct FileId {
  dev_t dev;
  ino_t ino;
  bool operator==(const FileId& o) const { return dev == o.dev && ino == o.ino; }
};

struct InputRecord {
  FileId id;
  std::filesystem::path path;
};

// Every file read so far (a handful per run: the dedup keeps a long-lived process small).
std::mutex& inputs_mutex() {
  static std::mutex m;
  return m;
}
std::vector<InputRecord>& inputs() {
  static std::vector<InputRecord> v;
  return v;
}

std::optional<FileId> file_id(const std::filesystem::path& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return std::nullopt;
  return FileId{st.st_dev, st.st_ino};
}

std::optional<FileId> fd_id(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return std::nullopt;
  return FileId{st.st_dev, st.st_ino};
}

std::string quoted(std::string_view flag, const std::filesystem::path& p) {
  return std::string(flag) + " " + excerpt_path(p.string());
}

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// The part after "<target>.tmp.": "<pid>", "<pid>.<n>", "<pid>.png" or "<pid>.gp".
bool temp_suffix(std::string_view rest, long* pid) {
  const std::size_t dot = rest.find('.');
  const std::string_view pid_text = rest.substr(0, dot);
  if (!all_digits(pid_text) || pid_text.size() > 9) return false;
  if (dot != std::string_view::npos) {
    const std::string_view tail = rest.substr(dot + 1);
    if (!all_digits(tail) && tail != "png" && tail != "gp") return false;
  }
  if (pid != nullptr) *pid = std::stol(std::string(pid_text));
  return true;
}

bool process_gone(long pid) {
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// A character device or FIFO, opened without blocking (a FIFO nobody reads fails at once
// instead of hanging), then written with blocking writes.
int open_stream(std::string_view flag, const std::filesystem::path& p) {
  const int fd = ::open(p.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);  // NOLINT
  if (fd < 0) {
    const int err = errno;
    throw RuntimeFailure("cannot write " + quoted(flag, p) + ": " +
                         (err == ENXIO ? "a FIFO that nobody reads" : std::strerror(err)));
  }
  const int fl = ::fcntl(fd, F_GETFL);
  if (fl >= 0) ::fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);  // NOLINT(hicpp-signed-bitwise)
  return fd;
}

// Writes `size` bytes at `data` (or, when data is null, the file `from`) to the stream `t`.
void write_stream(std::string_view flag, const std::filesystem::path& p, const OutputTarget& t,
                  const char* data, std::size_t size, const std::filesystem::path& from) {
  int fd = t.fd;
  if (t.kind == OutputKind::StdStream) {
    std::cout.flush();
    std::fflush(stdout);
  } else {
    fd = open_stream(flag, p);
  }
  bool ok = true;
  if (data != nullptr || from.empty()) {
    ok = write_all(fd, data, size);
  } else {
    const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);  // NOLINT
    ok = in >= 0;
    constexpr std::size_t kChunk = std::size_t{1} << 16;
    std::array<char, kChunk> buf{};
    while (ok) {
      const ssize_t n = ::read(in, buf.data(), buf.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ok = n == 0;
        break;
      }
      ok = write_all(fd, buf.data(), static_cast<std::size_t>(n));
    }
    if (in >= 0) ::close(in);
  }
  const int err = errno;
  const bool closed = t.kind == OutputKind::StdStream || ::close(fd) == 0;
  if (!ok || !closed) {
    throw RuntimeFailure("cannot write " + quoted(flag, p) + ": " + std::strerror(err));
  }
}

}  // namespace

void note_input(const std::filesystem::path& file) {
  const std::optional<FileId> id = file_id(file);
  if (!id) return;
  const std::lock_guard<std::mutex> lock(inputs_mutex());
  for (const auto& r : inputs()) {
    if (r.id == *id) return;
  }
  inputs().push_back({*id, file});
}

std::optional<std::filesystem::path> recorded_input(const std::filesystem::path& p) {
  const std::optional<FileId> id = file_id(p);
  if (!id) return std::nullopt;
  const std::lock_guard<std::mutex> lock(inputs_mutex());
  for (const auto& r : inputs()) {
    if (r.id == *id) return r.path;
  }
  return std::nullopt;
}

std::filesystem::path temp_path_for(const std::filesystem::path& target) {
  // Unique per process and call, so concurrent writers of different files never collide.
  static std::atomic_uint64_t counter{0};
  std::filesystem::path tmp = target;
  tmp += std::string(kTempMarker) + std::to_string(::getpid()) + "." + std::to_string(counter++);
  return tmp;
}

bool is_temp_name(std::string_view name, std::string_view target, long* pid) {
  if (!target.empty() && target.back() == '*') {
    const std::string_view prefix = target.substr(0, target.size() - 1);
    if (name.substr(0, prefix.size()) != prefix) return false;
    const std::size_t at = name.rfind(kTempMarker);
    if (at == std::string_view::npos || at <= prefix.size()) return false;
    return temp_suffix(name.substr(at + kTempMarker.size()), pid);
  }
  if (name.size() <= target.size() + kTempMarker.size()) return false;
  if (name.substr(0, target.size()) != target) return false;
  if (name.substr(target.size(), kTempMarker.size()) != kTempMarker) return false;
  return temp_suffix(name.substr(target.size() + kTempMarker.size()), pid);
}

void remove_stale_temps(const std::filesystem::path& dir, const std::vector<std::string>& targets) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::error_code type_ec;
    if (!entry.is_regular_file(type_ec) || entry.is_symlink(type_ec)) continue;
    const std::string name = entry.path().filename().string();
    for (const auto& t : targets) {
      if (is_temp_name(name, t)) {
        std::error_code ignored;
        std::filesystem::remove(entry.path(), ignored);
        break;
      }
    }
  }
}

void remove_dead_temps(const std::filesystem::path& target) {
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  const std::string name = target.filename().string();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::error_code type_ec;
    if (!entry.is_regular_file(type_ec) || entry.is_symlink(type_ec)) continue;
    long pid = 0;
    if (is_temp_name(entry.path().filename().string(), name, &pid) && process_gone(pid)) {
      std::error_code ignored;
      std::filesystem::remove(entry.path(), ignored);
    }
  }
}

OutputTarget output_target(std::string_view flag, const std::filesystem::path& p, bool overwrite) {
  if (p.empty()) throw UsageError(std::string(flag) + ": empty path (name a file)");
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) {
    const int err = errno;
    if (err != ENOENT) throw UsageError(quoted(flag, p) + ": " + std::strerror(err));
    return {OutputKind::Create, p};
  }
  const bool link = S_ISLNK(st.st_mode);
  if (link && ::stat(p.c_str(), &st) != 0) {
    throw UsageError(quoted(flag, p) +
                     ": a symbolic link to nothing (cac writes through a link to an existing file "
                     "only; name the file itself)");
  }
  if (S_ISDIR(st.st_mode)) throw UsageError(quoted(flag, p) + ": is a folder (name a file)");
  // This process's stdout or stderr, however named (/dev/stdout, /proc/self/fd/1, the file the
  // shell redirected it to): its descriptor, so the bytes land where the other output goes.
  const FileId id{st.st_dev, st.st_ino};
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    if (fd_id(fd) == id) return {OutputKind::StdStream, p, fd};
  }
  if (S_ISREG(st.st_mode)) {
    if (const auto input = recorded_input(p)) {
      throw UsageError(quoted(flag, p) + ": is one of this run's inputs (" +
                       excerpt_path(input->string()) + "); name another file");
    }
    if (!overwrite) {
      throw UsageError(quoted(flag, p) + ": exists; --overwrite replaces it, or name another file");
    }
    // Through a link: its target is replaced, the link stays.
    std::filesystem::path where = p;
    if (link) {
      std::error_code ec;
      where = std::filesystem::canonical(p, ec);
      if (ec) throw UsageError(quoted(flag, p) + ": cannot resolve the link: " + ec.message());
    }
    return {OutputKind::Replace, where};
  }
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return {OutputKind::Stream, p};
  throw UsageError(quoted(flag, p) +
                   ": is a block device or socket (cac writes files, character devices and "
                   "FIFOs)");
}

namespace {

bool is_file(const OutputTarget& t) {
  return t.kind == OutputKind::Create || t.kind == OutputKind::Replace;
}

// What a temporary file of `p` is named after: the file itself, or for a stream a name in the
// system's temporary folder.
std::filesystem::path temp_target(const OutputTarget& t, const std::filesystem::path& p) {
  return is_file(t) ? t.path
                    : std::filesystem::temp_directory_path() / ("cac-" + p.filename().string());
}

}  // namespace

void write_output(std::string_view flag, const std::filesystem::path& p, const std::string& content,
                  bool overwrite) {
  const OutputTarget t = output_target(flag, p, overwrite);
  if (is_file(t)) {
    write_file_atomic(t.path, content);
    return;
  }
  write_stream(flag, p, t, content.data(), content.size(), {});
}

std::filesystem::path output_temp_path(std::string_view flag, const std::filesystem::path& p,
                                       bool overwrite) {
  const OutputTarget t = output_target(flag, p, overwrite);
  if (is_file(t)) ensure_directory(t.path.parent_path());
  return temp_path_for(temp_target(t, p));
}

void remove_dead_output_temps(const OutputTarget& t, const std::filesystem::path& p) {
  remove_dead_temps(temp_target(t, p));
}

void commit_output(std::string_view flag, const std::filesystem::path& p,
                   const std::filesystem::path& tmp, bool overwrite) {
  std::error_code ignored;
  try {
    const OutputTarget t = output_target(flag, p, overwrite);
    if (is_file(t)) {
      std::error_code ec;
      std::filesystem::rename(tmp, t.path, ec);
      if (ec) {
        throw RuntimeFailure("cannot rename into " + excerpt_path(t.path.string()) + ": " +
                             ec.message());
      }
      return;
    }
    write_stream(flag, p, t, nullptr, 0, tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  std::filesystem::remove(tmp, ignored);
}

}  // namespace cac
