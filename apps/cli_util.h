// Small helpers shared by the subcommands: strict number parsing with errors that name the
// flag, the flag > file > default precedence of settings, and a progress line on stderr that
// shows only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "tasks/sweep_lock.h"

namespace cac::app {

// Parses a finite double; throws UsageError "FLAG: 'TEXT' is not a finite number".
double parse_double(std::string_view flag, std::string_view text);
// Parses an integer; throws UsageError naming the flag.
long long parse_int(std::string_view flag, std::string_view text);
// Parses a seed, an integer in [0, 2^64 - 1]; throws UsageError naming the flag (a negative or
// overflowing seed would otherwise wrap around silently).
std::uint64_t parse_seed(std::string_view flag, std::string_view text);
// The output directory of FLAG; throws UsageError for an empty path, which would write into
// the current folder.
std::filesystem::path out_dir(std::string_view flag, const std::string& text);
// An output folder claimed by one run: created if missing, locked for the claim's lifetime (two
// runs on one folder cannot interleave their files), and holding no earlier run's results.
class OutDir {
 public:
  // Throws UsageError "--out DIR: holds an earlier run's results (F, ...); --overwrite replaces
  // them" if any of `results` (names inside DIR; "frame_*" matches by prefix) exists and
  // !overwrite; with overwrite, removes them first, so that the folder never mixes two runs.
  // `command` names the lock's holder.
  OutDir(const std::filesystem::path& dir, std::string_view command,
         const std::vector<std::string>& results, bool overwrite);
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  tasks::DirLock lock_;
};

// Parses "a,b,c" into finite doubles; `expected` > 0 requires exactly that many.
std::vector<double> parse_double_list(std::string_view flag, std::string_view text,
                                      std::size_t expected = 0);
// Splits "a,b,c" into non-empty strings.
std::vector<std::string> parse_string_list(std::string_view flag, std::string_view text);

// The precedence of `cac train` and `cac sweep` settings: a flag given on the command line wins,
// then the key of the configuration file (train's --config, sweep.json on a resumed sweep), then
// the flag's default (for train's parameters: the preset). Returns the file's value of `key`
// when that is the one that applies, nullptr when the flag's (given or default) applies.
const nlohmann::json* file_setting(bool flag_given, const std::optional<nlohmann::json>& file,
                                   const char* key);

// Rewrites one status line on stderr at most every `interval` seconds, if stderr is a tty
// and not quiet. finish() ends the line.
class Progress {
 public:
  explicit Progress(bool quiet, double interval_s = 0.25);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  bool due();  // true when an update should be printed now (rate-limited)
  void print(const std::string& line);
  void finish();
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  double interval_s_;
  std::chrono::steady_clock::time_point last_{};
  bool printed_ = false;
};

}  // namespace cac::app
