// Small helpers shared by the subcommands: strict number parsing with errors that name the
// flag, output folders, and progress on stderr: a live line on a terminal, periodic one-line
// records in a batch job's log.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cac/core/agent.h"
#include "cac/tasks/presets/policy_task.h"
#include "cac/tasks/sweep/sweep_lock.h"
#include "cac/tasks/sweep/sweep_report.h"

namespace cac::app {

// Parses a finite double; throws UsageError "FLAG: 'TEXT' is not a finite number".
double parse_double(std::string_view flag, std::string_view text);
// Parses an integer; throws UsageError naming the flag.
long long parse_int(std::string_view flag, std::string_view text);
// Parses an integer of an int option; throws UsageError naming the flag, with at most an
// excerpt of the text, for one that is not an integer or does not fit an int.
int parse_int_option(std::string_view flag, std::string_view text);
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

// The default of --progress-interval [s]: a batch job's log shows a record every half minute,
// often enough to follow a sweep of hours (and the "at least once a minute").
inline constexpr double kDefaultProgressIntervalS = 30.0;

// The reference label of a comparison (cac compare, cac summarize): `requested`, which must be
// one of the cells' labels (else UsageError naming --baseline and the labels), or the first
// cell's label when empty.
std::string chosen_baseline(const std::vector<tasks::LabelledCell>& cells,
                            const std::string& requested);

// Parses --progress-interval: a finite number of seconds > 0; throws UsageError naming the flag.
double parse_progress_interval(std::string_view flag, std::string_view text);

// Adds --progress-interval SECONDS to `cmd`, its text into `target` (empty: not given).
void add_progress_interval_option(CLI::App* cmd, std::string& target);
// The interval from that text: kDefaultProgressIntervalS when empty, else parsed.
double progress_interval(const std::string& text);

// "45s", "8m32s", "2h05m": a duration for a progress line [s, rounded].
std::string duration_text(double seconds);

// Progress on stderr, in the form that suits where stderr goes. On a terminal: one status line
// rewritten in place at most every kLiveIntervalS (the caller's text). Elsewhere (a file or a
// pipe: a batch job, nohup): one record line every `record_interval_s`, e.g.
//   cac sweep: 412/2000 trials, 3.1 trials/s, ETA 8m32s
// with the rate and the ETA from this run's pace. `quiet` silences both.
class Progress {
 public:
  struct Options {
    bool quiet = false;
    double record_interval_s = kDefaultProgressIntervalS;
    std::string command;     // "cac sweep"
    std::string unit;        // "trials"
    bool eta_bound = false;  // the total is a cap the run may stop short of (train's epochs)
  };
  explicit Progress(Options options);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // Reports `done` of `total` units, `done_before` of them from before this run (a resumed
  // sweep's: left out of the rate). `line` builds the terminal's text, called only when it is
  // printed; `last` forces it out (the final state). Cheap when nothing is due.
  void update(long long done, long long total, const std::function<std::string()>& line,
              long long done_before = 0, bool last = false);
  // Ends the terminal line.
  void finish();
  bool live() const { return live_; }

  // The record line for these counts after `elapsed_s` of this run.
  static std::string record(const Options& options, long long done, long long total,
                            long long done_before, double elapsed_s);

 private:
  using Clock = std::chrono::steady_clock;
  Options options_;
  bool live_;    // stderr is a terminal: the rewritten line
  bool record_;  // stderr is not: the periodic records
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_live_{};
  Clock::time_point next_record_;
  bool printed_ = false;
};

// A saved agent and the task it is rolled out on (`cac render --policy`, `cac evaluate`).
struct LoadedPolicy {
  std::unique_ptr<core::Agent> agent;
  tasks::PolicyTask task;
};
// core::load_agent(request.policy), then tasks::resolve_policy_task; throws UsageError
// "--policy: FILE: ..." for a file that is not a saved agent, and as resolve_policy_task does.
LoadedPolicy load_policy(const tasks::PolicyTaskRequest& request);

}  // namespace cac::app
