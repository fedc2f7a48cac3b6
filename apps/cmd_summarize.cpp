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
#include "tasks/sweep/sweep_journal.h"
#include "tasks/sweep/sweep_report.h"
#include "tasks/sweep/sweep_summarize.h"

namespace cac::app {
namespace {

struct SummarizeArgs {
  std::vector<std::string> files;  // [LABEL=]FILE
  std::string max_epochs;          // text: parse_int_option names the flag
  std::string seed = "1";          // text, as cac sweep --seed: the default sweep's root seed
  std::string baseline;            // a label; empty: the first cell's
  std::string csv;                 // the comparison as CSV, if given
  bool overwrite = false;          // --csv may replace an existing file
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
  // A sweep's trials.csv whose sweep was stopped (or is running) lacks the trials of the
  // journal beside it, as --resume and compare read them.
  const std::filesystem::path path(in.file);
  const std::filesystem::path journal = path.parent_path() / tasks::kTrialsJournal;
  if (path.filename() == tasks::kTrialsCsv && std::filesystem::exists(journal)) {
    in.journal = journal.string();
    const int n = tasks::merge_stored_journal(read_file(journal), in.journal, in.rows);
    if (n > 0) {
      std::cerr << "cac: warning: " << in.journal << " holds " << n << " finished trial"
                << (n == 1 ? "" : "s")
                << " that trials.csv lacks (its sweep was stopped or is running): included\n";
    }
  }
  if (in.rows.empty()) throw UsageError(in.file + ": no trials");
  return in;
}

// A file named twice would pool every trial with itself.
void refuse_repeats(const std::vector<tasks::TrialsInput>& inputs) {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (std::size_t j = i + 1; j < inputs.size(); ++j) {
      std::error_code ec;
      if (std::filesystem::equivalent(inputs[i].file, inputs[j].file, ec) && !ec) {
        throw UsageError("summarize: " + inputs[j].file + " is " +
                         (inputs[i].file == inputs[j].file ? "given twice"
                                                           : "the same file as " + inputs[i].file));
      }
    }
  }
}

void run_summarize(const SummarizeArgs& args) {
  const std::uint64_t seed = parse_seed("--seed", args.seed);
  const int cap = parse_int_option("--max-epochs", args.max_epochs);
  std::vector<tasks::TrialsInput> inputs;
  for (const auto& f : args.files) {
    inputs.push_back(read_input(f));
    refuse_repeats(inputs);
  }
  const auto cells = tasks::summarize_trials(inputs, cap, seed);
  const std::string baseline = chosen_baseline(cells, args.baseline);
  // Every input is read: --csv must name none of them (nor, without --overwrite, any file).
  if (!args.csv.empty()) output_target("--csv", args.csv, args.overwrite);
  // File names and labels come from the inputs: printed with their control bytes escaped.
  std::string text = "Trials:";
  for (const auto& in : inputs) text += " " + in.file;
  text += "\n\n" + tasks::format_intervals_markdown(cells, cap);
  const std::string table = tasks::format_comparison_markdown(cells, baseline, cap);
  if (!table.empty()) text += "\n" + table;
  std::cout << terminal_text(text);
  if (!args.csv.empty()) {
    write_output("--csv", args.csv, tasks::format_comparison_csv(cells, baseline, cap),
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
      "gives its summary.md's numbers; the trials of a stopped sweep's journal beside its "
      "trials.csv are included. A file given twice is refused. See docs/sweep.md.");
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
