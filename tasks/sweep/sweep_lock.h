// One run per directory: an advisory lock on DIR/.sweep.lock held for the life of a run that
// writes the folder (sweep, train, render, cues, validate), and the removal of temporary files a
// killed writer left behind.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cac::tasks {

// Holds an advisory lock on DIR/.sweep.lock, so two processes never write the same files (every
// command that writes a folder takes it, not only the sweep). flock dies with the process, so a
// kill -9 leaves nothing to clean. The lock file is opened without following a link and must be
// a regular file (UsageError otherwise: a shared folder may hold a link to anywhere). The
// holder writes "COMMAND PID" into it, so that a refused run can say who holds the folder:
// UsageError "--out DIR: another cac train (pid 123) holds DIR/.sweep.lock ...".
class DirLock {
 public:
  explicit DirLock(const std::filesystem::path& dir, std::string_view command = "sweep");
  ~DirLock();  // closing releases the lock
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

// A kill -9 during write_file_atomic can leave "<file>.tmp.<pid>.<n>" behind; under the lock no
// other writer exists, so those of `files` (names inside `dir`) are stale and removed
// (base/output.h: only the temporary names the suite makes, never other files).
void remove_stale_temps(const std::filesystem::path& dir, const std::vector<std::string>& files);

}  // namespace cac::tasks
