// `cac summarize [LABEL=]TRIALS.csv ...`: the interval and comparison tables of `cac sweep`
// over stored trials.csv files without their sweep.json (docs/data keeps only those), so the
// numbers of docs/results.md come from the sweep's own statistics code.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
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
#include "cac/tasks/sweep/sweep_plan.h"
#include "cac/tasks/sweep/sweep_report.h"
#include "cac/tasks/sweep/sweep_request.h"
#include "cac/tasks/sweep/sweep_summarize.h"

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

// An input and, for a sweep folder's trials.csv, the cap its sweep ran with.
struct SummarizeInput {
  tasks::TrialsInput trials;
  std::optional<int> sweep_cap;  // max_epochs of the sweep.json beside it
  std::string plan_file;         // that sweep.json, for messages
};

SummarizeInput read_input(const std::string& arg) {
  SummarizeInput out;
  tasks::TrialsInput& in = out.trials;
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
  // A sweep folder's trials.csv: its sweep.json says the cap its failures ran to.
  if (path.filename() == tasks::kTrialsCsv) {
    if (const auto stored = tasks::read_stored_plan(path.parent_path())) {
      out.plan_file = (path.parent_path() / tasks::kSweepJson).string();
      out.sweep_cap = tasks::plan_from_json(*stored, out.plan_file).max_epochs;
    }
  }
  return out;
}

// The cap: --max-epochs, else the sweeps' own (the smallest, when they differ: sweeps of
// different budgets compare at one); without a sweep.json beside every input it must be given.
int chosen_cap(const SummarizeArgs& args, const std::vector<SummarizeInput>& inputs) {
  if (!args.max_epochs.empty()) return parse_int_option("--max-epochs", args.max_epochs);
  std::optional<int> cap;
  for (const auto& in : inputs) {
    if (!in.sweep_cap) {
      throw UsageError("--max-epochs is required: " + excerpt_path(in.trials.file) +
                       " has no sweep.json beside it to say the cap its trials ran to");
    }
    cap = cap ? std::min(*cap, *in.sweep_cap) : *in.sweep_cap;
  }
  return *cap;
}

// One line when the cap is below a sweep's own (a re-censoring), with the successes it removed.
std::string recensor_note(const std::vector<SummarizeInput>& inputs, int cap) {
  std::string below;  // the inputs whose sweep ran further
  long long removed = 0;
  long long successes = 0;
  for (const auto& in : inputs) {
    if (in.sweep_cap && *in.sweep_cap > cap) {
      below += (below.empty() ? "" : ", ") + in.plan_file + " " + std::to_string(*in.sweep_cap);
    }
    for (const auto& row : in.trials.rows) {
      if (!row.record.success()) continue;
      ++successes;
      if (*row.record.epochs_to_success > cap) ++removed;
    }
  }
  if (below.empty() && removed == 0) return "";
  return "Re-censored at " + std::to_string(cap) + " epochs" +
         (below.empty() ? "" : " (below the sweep's own cap: " + below + ")") + ": " +
         std::to_string(removed) + " of " + std::to_string(successes) +
         " successes came later and count as failures.\n";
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
  if (!args.max_epochs.empty()) parse_int_option("--max-epochs", args.max_epochs);  // flag first
  std::vector<SummarizeInput> read;
  std::vector<tasks::TrialsInput> inputs;
  for (const auto& f : args.files) {
    read.push_back(read_input(f));
    inputs.push_back(read.back().trials);
    refuse_repeats(inputs);
  }
  const int cap = chosen_cap(args, read);
  const auto cells = tasks::summarize_trials(inputs, cap, seed);
  const std::string baseline = chosen_baseline(cells, args.baseline);
  // Every input is read: --csv must name none of them (nor, without --overwrite, any file).
  if (!args.csv.empty()) output_target("--csv", args.csv, args.overwrite);
  // File names and labels come from the inputs: printed with their control bytes escaped.
  std::string text = "Trials:";
  for (const auto& in : inputs) text += " " + in.file;
  text += "\n\n" + recensor_note(read, cap);
  text += tasks::format_intervals_markdown(cells, cap);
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
      "summarize", "Interval and comparison tables of cac sweep over stored trials.csv files");
  cmd->footer(
      "Reads each trials.csv (a sweep's, or one kept without its folder) and prints the tables "
      "of summary.md over all of them: per label and dt the successes with a Wilson interval, "
      "median and p90 epochs and seconds over all trials (a failure beyond --max-epochs) with "
      "bootstrap intervals, then per dt each label against --baseline (median ratio, Fisher's "
      "p). Rows of one label and dt from several files are pooled. LABEL= names a file's rows "
      "(LABEL:algo if it holds several algorithms); without it a row's algo is its label. A "
      "success after more than --max-epochs epochs counts as a failure, so sweeps of different "
      "budgets compare at one (a line then says how many successes that removed). A sweep "
      "folder's trials.csv gives the cap: without --max-epochs it is its sweep.json's (the "
      "smallest of several); a file without one needs --max-epochs. With the sweep's --seed a "
      "folder's trials.csv gives its summary.md's numbers; the trials of a stopped sweep's journal "
      "beside its "
      "trials.csv are included. A file given twice is refused. See docs/sweep.md.");
  auto args = std::make_shared<SummarizeArgs>();
  cmd->add_option("files", args->files, "[LABEL=]TRIALS.csv, one or more")->required();
  cmd->add_option("--max-epochs", args->max_epochs,
                  "The cap the trials are judged by (epochs, >= 1): a failure counts as beyond "
                  "it; at most the sweep's own. Default: the sweep.json beside each trials.csv "
                  "(required for a file without one)");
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
