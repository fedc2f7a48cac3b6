// Strict number parsing for flags, the settings precedence, and progress on stderr.
#include "cac/apps/cli_util.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/number.h"
#include "cac/base/output.h"

namespace cac::app {

namespace {

std::filesystem::path created(const std::filesystem::path& dir) {
  ensure_directory(dir);
  return dir;
}

// The entries of DIR that `name` matches: the file itself, or with a trailing '*' every file
// whose name starts with what precedes it. A link counts as itself, even one to nothing.
std::vector<std::filesystem::path> matching(const std::filesystem::path& dir,
                                            const std::string& name) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  if (name.empty() || name.back() != '*') {
    if (std::filesystem::exists(std::filesystem::symlink_status(dir / name, ec))) {
      found.push_back(dir / name);
    }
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
  // Under the lock no other run writes here: a killed run's temporary files are stale.
  remove_stale_temps(dir, results);
  std::string found;
  std::vector<std::filesystem::path> old;
  for (const auto& f : results) {
    const auto m = matching(dir, f);
    if (!m.empty()) found += (found.empty() ? "" : ", ") + f;
    old.insert(old.end(), m.begin(), m.end());
  }
  if (found.empty()) return;
  // Only a regular file is an earlier run's result: a link, folder or device under a result's
  // name (a shared folder may hold anything) is never removed or written through.
  for (const auto& f : old) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(f, ec))) {
      throw UsageError("--out " + excerpt_path(dir.string()) + ": " +
                       excerpt_path(f.filename().string()) +
                       " is not a regular file (a link, folder or device); cac replaces only "
                       "its own results (remove it, or choose another --out)");
    }
  }
  if (!overwrite) {
    throw UsageError("--out " + excerpt_path(dir.string()) + ": holds an earlier run's results (" +
                     found + "); --overwrite replaces them, or choose another --out");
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

int parse_int_option(std::string_view flag, std::string_view text) {
  const long long v = parse_int(flag, text);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw UsageError(std::string(flag) + ": '" + excerpt(text) + "' is out of range for an int");
  }
  return static_cast<int>(v);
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

std::string chosen_baseline(const std::vector<tasks::LabelledCell>& cells,
                            const std::string& requested) {
  if (requested.empty()) return cells.front().label;
  if (std::any_of(cells.begin(), cells.end(),
                  [&](const tasks::LabelledCell& c) { return c.label == requested; })) {
    return requested;
  }
  std::string labels;
  for (const auto& c : cells) {
    if (labels.find("'" + c.label + "'") == std::string::npos) {
      labels += (labels.empty() ? "" : ", ") + std::string("'") + c.label + "'";
    }
  }
  throw UsageError("--baseline: '" + excerpt(requested) + "' is not one of " + labels);
}

double parse_progress_interval(std::string_view flag, std::string_view text) {
  // A day at most: a longer interval is no log at all, and the clock arithmetic stays in range.
  constexpr double kMaxIntervalS = 86400.0;
  const double s = parse_double(flag, text);
  if (!(s > 0.0 && s <= kMaxIntervalS)) {
    throw UsageError(std::string(flag) + ": must be in (0, 86400] seconds, got '" + excerpt(text) +
                     "'");
  }
  return s;
}

void add_progress_interval_option(CLI::App* cmd, std::string& target) {
  cmd->add_option("--progress-interval", target,
                  "Seconds between progress records when stderr is not a terminal (a batch "
                  "job's log; default 30)")
      ->type_name("SECONDS");
}

double progress_interval(const std::string& text) {
  return text.empty() ? kDefaultProgressIntervalS
                      : parse_progress_interval("--progress-interval", text);
}

std::string duration_text(double seconds) {
  constexpr long long kSecondsPerMinute = 60;
  constexpr long long kSecondsPerHour = 3600;
  const long long t = std::llround(std::max(0.0, seconds));
  char buf[48];
  if (t >= kSecondsPerHour) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / kSecondsPerHour,
                  (t % kSecondsPerHour) / kSecondsPerMinute);
  } else if (t >= kSecondsPerMinute) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", t / kSecondsPerMinute, t % kSecondsPerMinute);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", t);
  }
  return buf;
}

namespace {

// The terminal line's refresh period [s]: fast enough to look live, slow enough to cost nothing.
constexpr double kLiveIntervalS = 0.25;

// A rate with the digits that mean something: "3.1", "0.042", "850".
std::string rate_text(double per_s) {
  constexpr double kWholeFrom = 100.0;  // from here on, decimals are noise
  constexpr double kOneDecimalFrom = 1.0;
  char buf[32];
  if (per_s >= kWholeFrom) {
    std::snprintf(buf, sizeof buf, "%.0f", per_s);
  } else if (per_s >= kOneDecimalFrom) {
    std::snprintf(buf, sizeof buf, "%.1f", per_s);
  } else {
    std::snprintf(buf, sizeof buf, "%.2g", per_s);
  }
  return buf;
}

}  // namespace

Progress::Progress(Options options)
    : options_(std::move(options)),
      live_(!options_.quiet && ::isatty(::fileno(stderr)) != 0),
      record_(!options_.quiet && !live_),
      next_record_(start_ + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(options_.record_interval_s))) {}

Progress::~Progress() { finish(); }

std::string Progress::record(const Options& options, long long done, long long total,
                             long long done_before, double elapsed_s) {
  std::string out = options.command + ": " + std::to_string(done) + "/" + std::to_string(total) +
                    " " + options.unit;
  const long long ran = done - done_before;
  if (ran > 0 && elapsed_s > 0.0) {
    const double rate = static_cast<double>(ran) / elapsed_s;
    out += ", " + rate_text(rate) + " " + options.unit + "/s";
    // This run's mean pace: rough for units of unequal length, but the best a log line has.
    out += std::string(", ETA ") + (options.eta_bound ? "at most " : "") +
           duration_text(static_cast<double>(total - done) / rate);
  } else {
    out += ", " + duration_text(elapsed_s) + " in, none finished yet";
  }
  return out;
}

void Progress::update(long long done, long long total, const std::function<std::string()>& line,
                      long long done_before, bool last) {
  if (!live_ && !record_) return;
  const auto now = Clock::now();
  if (live_) {
    if (!last && printed_ &&
        std::chrono::duration<double>(now - last_live_).count() < kLiveIntervalS) {
      return;
    }
    last_live_ = now;
    // The line may quote input (an algorithm's name): no byte of it may steer the terminal.
    std::cerr << "\r\033[K" << terminal_text(line()) << std::flush;
    printed_ = true;
    return;
  }
  if (now < next_record_) return;
  // The next record one interval after this one's due time: a fixed cadence while updates come
  // often; after a long silence (a long epoch) the cadence restarts from now.
  const auto interval = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options_.record_interval_s));
  next_record_ += interval;
  if (next_record_ <= now) next_record_ = now + interval;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  std::cerr << terminal_text(record(options_, done, total, done_before, elapsed)) << "\n"
            << std::flush;
}

void Progress::finish() {
  if (live_ && printed_) std::cerr << "\n" << std::flush;
  printed_ = false;
}

LoadedPolicy load_policy(const tasks::PolicyTaskRequest& request) {
  LoadedPolicy out;
  try {
    out.agent = core::load_agent(request.policy);
  } catch (const UsageError& e) {
    throw UsageError(std::string("--policy: ") + e.what());
  }
  out.task = tasks::resolve_policy_task(
      request, {std::string(out.agent->algo()), out.agent->observation_dim()});
  return out;
}

}  // namespace cac::app
