// `cac compare DIR [DIR ...]`: the interval and comparison tables of `cac sweep` across sweep
// folders of one plan (two builds, or a sweep and its re-run), read from sweep.json and
// trials.csv; folders whose plans differ in more than the algorithms are refused.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/output.h"
#include "cac/tasks/sweep/sweep_files.h"
#include "cac/tasks/sweep/sweep_journal.h"
#include "cac/tasks/sweep/sweep_report.h"
#include "cac/tasks/sweep/sweep_resume.h"

namespace cac::app {
namespace {

struct CompareArgs {
  std::vector<std::string> dirs;
  std::string baseline;    // a label; empty: the first folder's first algorithm
  std::string csv;         // comparison.csv written here if given
  bool overwrite = false;  // --csv may replace an existing file
};

// What may differ between compared folders: the algorithms (and so their configurations) and
// the program version (comparing builds is the point). Everything else is the plan.
nlohmann::json comparable_plan(const tasks::SweepPlan& plan) {
  nlohmann::json j = tasks::plan_to_json(plan);
  for (const char* key : {"algos", "configs", "presets", "version"}) j.erase(key);
  return j;
}

// The folder as named on the command line, without trailing slashes ("runs/a/" -> "runs/a").
std::string dir_label(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

// A folder named twice would be compared with itself: its cells labelled DIR:algo twice over.
void refuse_repeats(const std::vector<std::string>& dirs) {
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    for (std::size_t j = i + 1; j < dirs.size(); ++j) {
      std::error_code ec;
      if (std::filesystem::equivalent(dirs[i], dirs[j], ec) && !ec) {
        throw UsageError("compare: " + dir_label(dirs[j]) + " is " +
                         (dir_label(dirs[i]) == dir_label(dirs[j])
                              ? "given twice"
                              : "the same folder as " + dir_label(dirs[i])));
      }
    }
  }
}

void run_compare(const CompareArgs& args) {
  if (args.dirs.empty()) {
    throw UsageError(
        "compare: give one or more sweep folders (cac sweep --out DIR), e.g. "
        "cac compare runs/a runs/b");
  }
  refuse_repeats(args.dirs);
  std::vector<tasks::StoredSweep> sweeps;
  for (const auto& dir : args.dirs) {
    sweeps.push_back(tasks::read_sweep_dir(dir));
    if (const int n = sweeps.back().journal_rows; n > 0) {
      std::cerr << "cac: warning: " << dir_label(dir) << "/" << tasks::kTrialsJournal << " holds "
                << n << " finished trial" << (n == 1 ? "" : "s")
                << " that trials.csv lacks (its sweep was stopped or is running): included\n";
    }
  }
  const nlohmann::json reference = comparable_plan(sweeps.front().plan);
  for (std::size_t i = 1; i < sweeps.size(); ++i) {
    if (const auto d = tasks::first_difference(reference, comparable_plan(sweeps[i].plan))) {
      throw UsageError("compare: " + dir_label(args.dirs.front()) + " and " +
                       dir_label(args.dirs[i]) + " are different sweeps: '" + d->path + "' is " +
                       excerpt(d->stored.dump()) + " against " + excerpt(d->requested.dump()) +
                       " (only the algorithms may differ)");
    }
  }
  // An algorithm in more than one folder is labelled DIR:algo everywhere it appears.
  std::map<std::string, int> seen;
  for (const auto& s : sweeps) {
    for (const auto& a : s.plan.algos) ++seen[a];
  }
  std::vector<tasks::LabelledCell> cells;
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    for (auto& c : tasks::labelled_cells(sweeps[i].plan, sweeps[i].results)) {
      if (seen[c.label] > 1) c.label = dir_label(args.dirs[i]) + ":" + c.label;
      cells.push_back(std::move(c));
    }
  }
  const std::string baseline = chosen_baseline(cells, args.baseline);
  // Every input is read: --csv must name none of them (nor, without --overwrite, any file).
  if (!args.csv.empty()) output_target("--csv", args.csv, args.overwrite);
  const int cap = sweeps.front().plan.max_epochs;
  // Labels and folder names come from the inputs: printed with their control bytes escaped.
  std::string text = "Sweeps:";
  for (const auto& d : args.dirs) text += " " + dir_label(d);
  text += "\n\n" + tasks::format_intervals_markdown(cells, cap) + "\n";
  const std::string table = tasks::format_comparison_markdown(cells, baseline, cap);
  text += table.empty() ? "No cell to compare with " + baseline + ".\n" : table;
  std::cout << terminal_text(text);
  if (!args.csv.empty()) {
    write_output("--csv", args.csv, tasks::format_comparison_csv(cells, baseline, cap),
                 args.overwrite);
  }
}

void setup_compare(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Comparison table (intervals, median ratios, Fisher tests) across sweep folders");
  cmd->footer(
      "Reads DIR/sweep.json and DIR/trials.csv of each folder (finished trials only, with those "
      "of DIR/trials.journal.csv that trials.csv lacks when its sweep was stopped) and prints "
      "the tables of summary.md over all of them: per algorithm and dt the successes with a "
      "Wilson interval, median and p90 epochs and seconds over all trials with bootstrap "
      "intervals (seeded as in the folder's own summary), then per dt each algorithm against "
      "--baseline. The folders' plans must agree in everything but the algorithms and the "
      "program version; an algorithm present in several folders is labelled DIR:algo. See "
      "docs/sweep.md.");
  auto args = std::make_shared<CompareArgs>();
  // Not ->required(): CLI11's "dirs is required" names no command; run_compare says what to give.
  cmd->add_option("dirs", args->dirs, "Sweep folders (cac sweep --out), one or more");
  cmd->add_option("--baseline", args->baseline,
                  "Reference label (an algorithm, or DIR:algo; default: the first folder's "
                  "first algorithm)");
  cmd->add_option("--csv", args->csv,
                  "Also write the comparison as CSV to this file (or a stream: /dev/stdout)");
  cmd->add_flag("--overwrite", args->overwrite,
                "Replace an existing --csv file (refused otherwise)");
  cmd->callback([args]() { run_compare(*args); });
}

}  // namespace

CAC_REGISTER_COMMAND("compare", 45, setup_compare)

}  // namespace cac::app
