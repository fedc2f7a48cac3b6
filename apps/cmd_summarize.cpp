// `cac summarize [LABEL=]TRIALS.csv ...`: the interval and comparison tables of `cac sweep`
// over stored trials.csv files without their sweep.json (docs/data keeps only those), so the
// numbers of docs/results.md come from the sweep's own statistics code.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_util.h"
#include "apps/commands.h"
#include "base/error.h"
#include "base/excerpt.h"
#include "base/fileio.h"
#include "base/output.h"
#include "tasks/sweep/sweep_files.h"
#include "tasks/sweep/sweep_summarize.h"

namespace cac::app {
namespace {

struct SummarizeArgs {
  std::vector<std::string> files;  // [LABEL=]FILE
  int max_epochs = 0;
  std::string seed = "1";  // text, as cac sweep --seed: the default sweep's root seed
  std::string baseline;    // a label; empty: the first cell's
  std::string csv;         // the comparison as CSV, if given
  bool overwrite = false;  // --csv may replace an existing file
};

tasks::TrialsInput read_input(const std::string& arg) {
  tasks::TrialsInput in;
  const auto eq = arg.find('=');
  in.file = eq == std::string::npos ? arg : arg.substr(eq + 1);
  if (eq != std::string::npos) {
    in.label = arg.substr(0, eq);
    if (in.label.empty() || in.file.empty()) {
      throw UsageError("summarize: '" + excerpt_path(arg) + "' is not [LABEL=]TRIALS.csv");
    }
  }
  if (!std::filesystem::is_regular_file(in.file)) {
    throw UsageError(excerpt_path(in.file) + ": no such file");
  }
  in.rows = tasks::parse_stored_trials(read_file(in.file), in.file);
  if (in.rows.empty()) throw UsageError(in.file + ": no trials");
  return in;
}

void run_summarize(const SummarizeArgs& args) {
  const std::uint64_t seed = parse_seed("--seed", args.seed);
  std::vector<tasks::TrialsInput> inputs;
  for (const auto& f : args.files) inputs.push_back(read_input(f));
  const auto cells = tasks::summarize_trials(inputs, args.max_epochs, seed);
  const std::string baseline = chosen_baseline(cells, args.baseline);
  // Every input is read: --csv must name none of them (nor, without --overwrite, any file).
  if (!args.csv.empty()) output_target("--csv", args.csv, args.overwrite);
  // File names and labels come from the inputs: printed with their control bytes escaped.
  std::string text = "Trials:";
  for (const auto& in : inputs) text += " " + in.file;
  text += "\n\n" + tasks::format_intervals_markdown(cells, args.max_epochs);
  const std::string table = tasks::format_comparison_markdown(cells, baseline, args.max_epochs);
  if (!table.empty()) text += "\n" + table;
  std::cout << terminal_text(text);
  if (!args.csv.empty()) {
    write_output("--csv", args.csv, tasks::format_comparison_csv(cells, baseline, args.max_epochs),
                 args.overwrite);
  }
}

void setup_summarize(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "summarize",
      "Interval and comparison tables of cac sweep over stored trials.csv files (no sweep.json)");
  cmd->footer(
      "Reads each trials.csv (a sweep's, or one kept without its folder) and prints the tables "
      "of summary.md over all of them: per label and dt the successes with a Wilson interval, "
      "median and p90 epochs and seconds over all trials (a failure beyond --max-epochs) with "
      "bootstrap intervals, then per dt each label against --baseline (median ratio, Fisher's "
      "p). Rows of one label and dt from several files are pooled. LABEL= names a file's rows "
      "(LABEL:algo if it holds several algorithms); without it a row's algo is its label. A "
      "success after more than --max-epochs epochs counts as a failure, so sweeps of different "
      "budgets compare at one. With the sweep's --seed and --max-epochs a folder's trials.csv "
      "gives its summary.md's numbers. See docs/sweep.md.");
  auto args = std::make_shared<SummarizeArgs>();
  cmd->add_option("files", args->files, "[LABEL=]TRIALS.csv, one or more")->required();
  cmd->add_option("--max-epochs", args->max_epochs,
                  "The cap the trials were judged by (epochs, >= 1): a failure counts as beyond "
                  "it; at most the sweep's own --max-epochs")
      ->required();
  cmd->add_option("--seed", args->seed,
                  "Root seed of the bootstrap intervals (the sweep's --seed reproduces its "
                  "summary)")
      ->capture_default_str();
  cmd->add_option("--baseline", args->baseline,
                  "Reference label of the comparison (default: the first label)");
  cmd->add_option("--csv", args->csv,
                  "Also write the comparison as CSV to this file (or a stream: /dev/stdout)");
  cmd->add_flag("--overwrite", args->overwrite,
                "Replace an existing --csv file (refused otherwise)");
  cmd->callback([args]() { run_summarize(*args); });
}

}  // namespace

CAC_REGISTER_COMMAND("summarize", 46, setup_summarize)

}  // namespace cac::app
