// Strict number parsing for flags, the settings precedence, and the terminal progress line.
#include "apps/cli_util.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "base/error.h"
#include "base/excerpt.h"
#include "base/fileio.h"
#include "base/number.h"

namespace cac::app {

namespace {
std::filesystem::path created(const std::filesystem::path& dir) {
  ensure_directory(dir);
  return dir;
}
}  // namespace

namespace {
// The entries of DIR that `name` matches: the file itself, or with a trailing '*' every file
// whose name starts with what precedes it.
std::vector<std::filesystem::path> matching(const std::filesystem::path& dir,
                                            const std::string& name) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  if (name.empty() || name.back() != '*') {
    if (std::filesystem::exists(dir / name, ec)) found.push_back(dir / name);
    return found;
  }
  const std::string prefix = name.substr(0, name.size() - 1);
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path());
  }
  return found;
}
}  // namespace

OutDir::OutDir(const std::filesystem::path& dir, std::string_view command,
               const std::vector<std::string>& results, bool overwrite)
    : dir_(dir), lock_(created(dir), command) {
  std::string found;
  std::vector<std::filesystem::path> old;
  for (const auto& f : results) {
    const auto m = matching(dir, f);
    if (!m.empty()) found += (found.empty() ? "" : ", ") + f;
    old.insert(old.end(), m.begin(), m.end());
  }
  if (found.empty()) return;
  if (!overwrite) {
    throw UsageError("--out " + dir.string() + ": holds an earlier run's results (" + found +
                     "); --overwrite replaces them, or choose another --out");
  }
  for (const auto& f : old) {
    std::error_code ec;
    std::filesystem::remove(f, ec);
    if (ec) throw RuntimeFailure("cannot remove " + f.string() + ": " + ec.message());
  }
}

double parse_double(std::string_view flag, std::string_view text) {
  double v = 0.0;
  if (!parse_number(trim(text), v)) {
    throw UsageError(std::string(flag) + ": '" + excerpt(text) + "' is not a finite number");
  }
  return v;
}

long long parse_int(std::string_view flag, std::string_view text) {
  long long v = 0;
  if (!parse_number(trim(text), v)) {
    throw UsageError(std::string(flag) + ": '" + excerpt(text) + "' is not an integer");
  }
  return v;
}

std::uint64_t parse_seed(std::string_view flag, std::string_view text) {
  std::uint64_t v = 0;
  if (!parse_number(trim(text), v)) {
    throw UsageError(std::string(flag) + ": '" + excerpt(text) +
                     "' is not an integer in [0, 18446744073709551615]");
  }
  return v;
}

std::filesystem::path out_dir(std::string_view flag, const std::string& text) {
  if (trim(text).empty()) {
    throw UsageError(std::string(flag) + ": empty path (name the output directory)");
  }
  return text;
}

std::vector<std::string> parse_string_list(std::string_view flag, std::string_view text) {
  std::vector<std::string> out;
  for (const std::string_view raw : split(text, ',')) {
    const std::string_view item = trim(raw);
    if (item.empty()) {
      throw UsageError(std::string(flag) + ": empty item in list '" + excerpt(text) + "'");
    }
    out.emplace_back(item);
  }
  return out;
}

std::vector<double> parse_double_list(std::string_view flag, std::string_view text,
                                      std::size_t expected) {
  std::vector<double> out;
  for (const auto& item : parse_string_list(flag, text)) out.push_back(parse_double(flag, item));
  if (expected > 0 && out.size() != expected) {
    throw UsageError(std::string(flag) + ": expected " + std::to_string(expected) +
                     " comma-separated numbers, got " + std::to_string(out.size()) + " in '" +
                     excerpt(text) + "'");
  }
  return out;
}

const nlohmann::json* file_setting(bool flag_given, const std::optional<nlohmann::json>& file,
                                   const char* key) {
  if (flag_given || !file) return nullptr;
  const auto it = file->find(key);
  return it == file->end() ? nullptr : &*it;
}

Progress::Progress(bool quiet, double interval_s)
    : enabled_(!quiet && ::isatty(::fileno(stderr)) != 0), interval_s_(interval_s) {}

Progress::~Progress() { finish(); }

bool Progress::due() {
  if (!enabled_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (printed_ && std::chrono::duration<double>(now - last_).count() < interval_s_) return false;
  last_ = now;
  return true;
}

void Progress::print(const std::string& line) {
  if (!enabled_) return;
  std::cerr << "\r\033[K" << line << std::flush;
  printed_ = true;
}

void Progress::finish() {
  if (enabled_ && printed_) std::cerr << "\n" << std::flush;
  printed_ = false;
}

}  // namespace cac::app
