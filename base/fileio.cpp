// Atomic whole-file writes and whole-file reads with errors that name the file.
#include "base/fileio.h"

#include <unistd.h>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "base/error.h"

namespace cac {

void ensure_directory(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RuntimeFailure("cannot create directory " + dir.string() + ": " + ec.message());
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  ensure_directory(path.parent_path());
  // Unique per process and call, so concurrent writers of different files never collide.
  static std::atomic_uint64_t counter{0};
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw RuntimeFailure("cannot write " + tmp.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw RuntimeFailure("write failed for " + path.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw RuntimeFailure("cannot rename into " + path.string() + ": " + ec.message());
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
  return text;
}

}  // namespace cac
