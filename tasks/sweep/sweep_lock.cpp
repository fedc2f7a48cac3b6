// The sweep directory's flock and the cleanup of stale temporary files.
#include "tasks/sweep/sweep_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>
#include <system_error>

#include "base/error.h"

namespace cac::tasks {

namespace {
constexpr const char* kLockFile = ".sweep.lock";
constexpr const char* kTempMarker = ".tmp.";
constexpr mode_t kLockFileMode = 0644;  // rw-r--r--
}  // namespace

DirLock::DirLock(const std::filesystem::path& dir, std::string_view command) {
  const std::filesystem::path p = dir / kLockFile;
  fd_ = ::open(p.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, kLockFileMode);
  if (fd_ < 0) throw RuntimeFailure("cannot open lock file " + p.string());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw UsageError("--out " + dir.string() + ": another cac " + std::string(command) +
                     " is running there (or another cac run that writes this folder)");
  }
}

DirLock::~DirLock() { ::close(fd_); }

void remove_stale_temps(const std::filesystem::path& dir, const std::vector<std::string>& files) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    for (const auto& f : files) {
      if (name.rfind(f + kTempMarker, 0) == 0) {
        std::error_code ignored;
        std::filesystem::remove(entry.path(), ignored);
      }
    }
  }
}

}  // namespace cac::tasks
