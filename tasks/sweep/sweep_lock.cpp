// The directory's flock, who holds it, and the cleanup of stale temporary files.
#include "cac/tasks/sweep/sweep_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/output.h"

namespace cac::tasks {

namespace {

constexpr const char* kLockFile = ".sweep.lock";
constexpr mode_t kLockFileMode = 0644;    // rw-r--r--
constexpr std::size_t kHolderBytes = 64;  // "validate 4194304\n" and room to spare

// "train (pid 123)" from the lock file's "train 123", if it holds exactly a command the suite
// has and a pid: the file is input like any other (a shared folder may hold anything).
std::string holder_of(int fd) {
  std::array<char, kHolderBytes> buf{};
  const ssize_t n = ::pread(fd, buf.data(), buf.size() - 1, 0);
  if (n <= 0) return {};
  std::string text(buf.data(), static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const std::size_t space = text.find(' ');
  if (space == std::string::npos) return {};
  const std::string command = text.substr(0, space);
  const std::string pid = text.substr(space + 1);
  bool known = false;
  for (const char* c : {"sweep", "train", "render", "cues", "validate"}) known |= command == c;
  if (!known || pid.empty() || pid.size() > 9 ||
      pid.find_first_not_of("0123456789") != std::string::npos) {
    return {};
  }
  return command + " (pid " + pid + ")";
}

[[noreturn]] void refuse_lock_file(const std::filesystem::path& dir, const char* what) {
  throw UsageError("--out " + excerpt_path(dir.string()) + ": " + kLockFile + " is " + what +
                   ", not the lock file cac makes (remove it, or choose another --out)");
}

}  // namespace

DirLock::DirLock(const std::filesystem::path& dir, std::string_view command) {
  const std::filesystem::path p = dir / kLockFile;
  struct stat st {};
  if (::lstat(p.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    refuse_lock_file(dir, S_ISLNK(st.st_mode)   ? "a symbolic link"
                          : S_ISDIR(st.st_mode) ? "a folder"
                                                : "a device or FIFO");
  }
  // O_NOFOLLOW: a link planted since is not followed; O_NONBLOCK: nor does a FIFO block us.
  fd_ = ::open(p.c_str(),  // NOLINT(cppcoreguidelines-pro-type-vararg)
               O_CREAT | O_RDWR | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, kLockFileMode);
  if (fd_ < 0) {
    if (errno == ELOOP) refuse_lock_file(dir, "a symbolic link");
    throw RuntimeFailure("cannot open lock file " + excerpt_path((dir / kLockFile).string()) +
                         ": " + std::strerror(errno));
  }
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    refuse_lock_file(dir, "not a regular file");
  }
  // The holder rewrites the file: it must be one of ours (at most "COMMAND PID"), not another
  // file under a hard link (root would truncate it).
  if (st.st_nlink != 1 || st.st_size > static_cast<off_t>(kHolderBytes)) {
    ::close(fd_);
    refuse_lock_file(dir,
                     st.st_nlink != 1 ? "a hard link to another file" : "a file of other content");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = holder_of(fd_);
    ::close(fd_);
    throw UsageError("--out " + excerpt_path(dir.string()) + ": another cac " +
                     (holder.empty() ? "run (sweep, train, render, cues or validate)" : holder) +
                     " holds its lock (" + kLockFile +
                     "): one run writes a folder at a time (wait for it, or choose another --out)");
  }
  // Who holds it, for the message above; best effort (a full disk must not stop the run).
  const std::string me = std::string(command) + " " + std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t ignored = ::pwrite(fd_, me.data(), me.size(), 0);
  }
}

DirLock::~DirLock() { ::close(fd_); }

void remove_stale_temps(const std::filesystem::path& dir, const std::vector<std::string>& files) {
  cac::remove_stale_temps(dir, files);
}

}  // namespace cac::tasks
