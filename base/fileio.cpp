// Atomic whole-file writes and whole-file reads with errors that name the file.
#include "cac/base/fileio.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/output.h"

namespace cac {

namespace {
constexpr mode_t kNewFileMode = 0666;  // rw for all, less the umask: what std::ofstream gives
}  // namespace

void ensure_directory(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RuntimeFailure("cannot create directory " + dir.string() + ": " + ec.message());
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  // Only a regular file (or nothing) is replaced: a link or a device in an output folder (a
  // shared folder may hold anything) is refused, never renamed over or written through.
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw UsageError(excerpt_path(path.string()) +
                     (S_ISLNK(st.st_mode) ? ": is a symbolic link" : ": is not a regular file") +
                     "; cac replaces only regular files in its output folder (remove it, or "
                     "choose another folder)");
  }
  ensure_directory(path.parent_path());
  const std::filesystem::path tmp = temp_path_for(path);
  // O_EXCL | O_NOFOLLOW: a link planted under the temporary name is never followed.
  const int fd = ::open(tmp.c_str(),  // NOLINT(cppcoreguidelines-pro-type-vararg)
                        O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, kNewFileMode);
  if (fd < 0) {
    throw RuntimeFailure("cannot write " + excerpt_path(tmp.string()) + ": " +
                         std::strerror(errno));
  }
  const char* data = content.data();
  std::size_t left = content.size();
  int err = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  std::error_code ignored;
  if (err != 0) {
    std::filesystem::remove(tmp, ignored);
    throw RuntimeFailure("write failed for " + excerpt_path(path.string()));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ignored);
    throw RuntimeFailure("cannot rename into " + excerpt_path(path.string()) + ": " + ec.message());
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw UsageError("file not found or not a regular file: " + path.string());
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxInputBytes) {
    throw UsageError(path.string() + ": " + std::to_string(size) + " bytes exceeds the limit of " +
                     std::to_string(kMaxInputBytes) + " bytes (64 MiB) of an input file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read file: " + path.string());
  // Read into a string of the file's size: a stream copied out would hold the input twice.
  std::string text;
  if (!ec) text.reserve(static_cast<std::size_t>(size));
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  std::vector<char> buf(kChunk);
  while (in.read(buf.data(), static_cast<std::streamsize>(kChunk)) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputBytes) {  // it grew while read (or a size the stat did not know)
      throw UsageError(path.string() + ": exceeds the limit of " + std::to_string(kMaxInputBytes) +
                       " bytes (64 MiB) of an input file");
    }
  }
  if (in.bad()) throw UsageError("cannot read file: " + path.string());
  note_input(path);
  return text;
}

}  // namespace cac
