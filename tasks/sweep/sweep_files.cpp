// trials.csv, summary.csv, summary.md and comparison.csv written through CsvTable, and
// trials.csv read back strictly (every cell checked against the plan).
#include "tasks/sweep/sweep_files.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/csv.h"
#include "base/error.h"
#include "base/excerpt.h"
#include "base/number.h"
#include "tasks/sweep/sweep_seeds.h"
#include "tasks/sweep/sweep_stats.h"

namespace cac::tasks {

namespace {

// The contract's columns (docs/cli.md), then ours: added at the end, so readers by position
// of the contract's columns are unaffected.
constexpr const char* kTrialsHeader =
    "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s,outcome";
constexpr const char* kSummaryHeader =
    "algo,dt,trials,successes,success_rate,mean_epochs,median_epochs,p10_epochs,p90_epochs,"
    "diverged,success_rate_lo,success_rate_hi,median_all_epochs,median_all_epochs_lo,"
    "median_all_epochs_hi,p90_all_epochs,p90_all_epochs_lo,p90_all_epochs_hi,median_seconds,"
    "median_seconds_lo,median_seconds_hi,p90_seconds,p90_seconds_lo,p90_seconds_hi";
constexpr const char* kComparisonHeader =
    "dt,algo,baseline,median_ratio,median_ratio_lo,median_ratio_hi,algo_successes,algo_trials,"
    "baseline_successes,baseline_trials,fisher_p";
// trials.csv as the first version wrote it (no outcome: divergence then stopped the sweep, so
// every failure in it is stuck). Still read, so such a sweep can be resumed.
constexpr const char* kLegacyTrialsHeader =
    "algo,dt,trial,seed,success,epochs_to_success,epochs,steps,wall_s";
constexpr std::size_t kLegacyColumns = 9;
constexpr std::size_t kColumns = 10;
// Milliseconds are plenty for a trial's wall time and keep the column short.
constexpr int kWallDecimals = 3;
// Summary statistics are for reading and plotting; six significant digits hide float noise
// (e.g. 0.30000000000000004) while keeping every epoch count up to 999999 exact.
constexpr int kStatDigits = 6;
// Markdown is read, not parsed: rates to two decimals, ratios and p to 3 digits.
constexpr int kRateDecimals = 2;
constexpr int kShortDigits = 3;
// Seconds of experience run from tens to tens of thousands: fixed decimals, no exponents.
constexpr int kSecondsDecimals = 1;

// An epoch statistic that falls on a failed trial is only known to exceed the cap.
std::string epochs_text(double v, int cap, int digits = kStatDigits) {
  if (!std::isinf(v)) return format_significant(v, digits);
  std::string out(">");  // appended, not ">" + string: gcc 12 warns falsely (-Wrestrict)
  out += std::to_string(cap);
  return out;
}
std::string seconds_text(double v, int digits = kStatDigits) {
  return std::isinf(v) ? "inf" : format_significant(v, digits);
}
std::string bounded_text(const std::optional<Bounded>& b, int digits = kStatDigits) {
  if (!b) return "";
  std::string out =
      b->side == Bounded::Side::Below ? "<" : (b->side == Bounded::Side::Above ? ">" : "");
  out += format_significant(b->value, digits);
  return out;
}
std::string dash_if_empty(const std::string& s) { return s.empty() ? "–" : s; }

const LabelledCell* find_cell(const std::vector<LabelledCell>& cells, const std::string& label,
                              double dt) {
  for (const auto& c : cells) {
    if (c.label == label && c.dt == dt) return &c;
  }
  return nullptr;
}

// The distinct dts and labels in order of first appearance.
std::vector<double> cell_dts(const std::vector<LabelledCell>& cells) {
  std::vector<double> dts;
  for (const auto& c : cells) {
    if (std::find(dts.begin(), dts.end(), c.dt) == dts.end()) dts.push_back(c.dt);
  }
  return dts;
}
std::vector<std::string> cell_labels(const std::vector<LabelledCell>& cells) {
  std::vector<std::string> labels;
  for (const auto& c : cells) {
    if (std::find(labels.begin(), labels.end(), c.label) == labels.end()) {
      labels.push_back(c.label);
    }
  }
  return labels;
}

std::string resolve_baseline(const SweepPlan& plan, const std::string& baseline) {
  return baseline.empty() ? plan.algos.front() : baseline;
}

// Every comparison row: (dt, other label, its comparison against the baseline).
struct ComparisonRow {
  double dt;
  const LabelledCell* algo;
  const LabelledCell* baseline;
  CellComparison cmp;
};
std::vector<ComparisonRow> comparison_rows(const std::vector<LabelledCell>& cells,
                                           const std::string& baseline, int cap) {
  std::vector<ComparisonRow> rows;
  for (const double dt : cell_dts(cells)) {
    const LabelledCell* ref = find_cell(cells, baseline, dt);
    if (ref == nullptr || !ref->stats) continue;
    for (const auto& label : cell_labels(cells)) {
      const LabelledCell* c = find_cell(cells, label, dt);
      if (label == baseline || c == nullptr || !c->stats) continue;
      rows.push_back({dt, c, ref, compare_cells(*ref->stats, *c->stats, cap)});
    }
  }
  return rows;
}

std::vector<std::string> columns(std::string_view header) {
  std::vector<std::string> out;
  for (const std::string_view c : split(header, ',')) out.emplace_back(c);
  return out;
}

std::string format_stat(const std::optional<double>& v) {
  return v ? format_significant(*v, kStatDigits) : std::string();
}

std::string_view strip_cr(std::string_view s) {
  return (!s.empty() && s.back() == '\r') ? s.substr(0, s.size() - 1) : s;
}

// A trials.csv row's cells after algo, dt, trial and seed: the record, checked for consistency.
TrialRecord parse_record(const std::vector<std::string_view>& f, bool legacy,
                         const std::string& where) {
  TrialRecord o;
  if (f[4] != "0" && f[4] != "1") {
    throw UsageError(where + "success must be 0 or 1, got '" + excerpt(f[4]) + "'");
  }
  const bool success = f[4] == "1";
  if (success) {
    int ets = 0;
    if (!parse_number(f[5], ets) || ets < 0) {
      throw UsageError(where + "bad epochs_to_success '" + excerpt(f[5]) + "'");
    }
    o.epochs_to_success = ets;
  } else if (!f[5].empty()) {
    throw UsageError(where + "epochs_to_success must be empty for a failed trial");
  }
  if (!parse_number(f[6], o.epochs) || o.epochs < 0) {
    throw UsageError(where + "bad epochs '" + excerpt(f[6]) + "'");
  }
  if (!parse_number(f[7], o.steps) || o.steps < 0) {
    throw UsageError(where + "bad steps '" + excerpt(f[7]) + "'");
  }
  if (!parse_number(f[8], o.wall_s) || !(o.wall_s >= 0.0)) {
    throw UsageError(where + "bad wall_s '" + excerpt(f[8]) + "'");
  }
  const auto failure = [&](std::string_view text) {
    const auto named = enum_from_name<TrialOutcome>(text);
    return named == TrialOutcome::Diverged ? TrialOutcome::Diverged : TrialOutcome::Stuck;
  };
  const std::string_view outcome =
      legacy ? enum_name(success ? TrialOutcome::Success : TrialOutcome::Stuck) : f[9];
  o.outcome = success ? TrialOutcome::Success : failure(outcome);
  if (outcome != enum_name(o.outcome)) {
    throw UsageError(where + "outcome '" + excerpt(outcome) + "' does not fit success " +
                     excerpt(f[4]));
  }
  return o;
}

}  // namespace

namespace {

void add_trial_row(CsvTable& csv, const TrialTask& task, const TrialRecord& r) {
  csv.add(task.algo).add(task.dt).add(task.trial).add(static_cast<unsigned long long>(task.seed));
  csv.add(r.success() ? "1" : "0");
  if (r.epochs_to_success) {
    csv.add(*r.epochs_to_success);
  } else {
    csv.add("");
  }
  csv.add(r.epochs).add(r.steps).add(format_fixed(r.wall_s, kWallDecimals));
  csv.add(enum_name(r.outcome));
  csv.end_row();
}

}  // namespace

std::string trials_csv_header() { return std::string(kTrialsHeader) + "\n"; }

std::string format_trial_row(const TrialTask& task, const TrialRecord& record) {
  CsvTable csv(columns(kTrialsHeader));
  add_trial_row(csv, task, record);
  return csv.text().substr(std::char_traits<char>::length(kTrialsHeader) + 1);
}

std::string format_trials_csv(const SweepPlan& plan, const SweepResults& results) {
  CsvTable csv(columns(kTrialsHeader));
  for (const auto& task : make_tasks(plan)) {
    const auto& r = results.at(task.index);
    if (r) add_trial_row(csv, task, *r);
  }
  return csv.text();
}

namespace {

std::string summary_csv(const SweepPlan& plan, const SweepResults& results,
                        const std::vector<LabelledCell>& stats) {
  const auto cells = summarize_cells(plan, results);
  CsvTable csv(columns(kSummaryHeader));
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      const CellSummary& c = cells[plan.cell_index(a, d)];
      csv.add(plan.algos[a]).add(plan.dts[d]).add(c.trials).add(c.successes);
      for (const auto& stat :
           {c.success_rate, c.mean_epochs, c.median_epochs, c.p10_epochs, c.p90_epochs}) {
        csv.add(format_stat(stat));
      }
      csv.add(c.diverged);
      const auto& s = stats[plan.cell_index(a, d)].stats;
      if (s) {
        csv.add(format_stat(s->success_rate.lo)).add(format_stat(s->success_rate.hi));
        for (const Bootstrap* b : {&s->median_epochs, &s->p90_epochs}) {
          for (const double v : {b->value, b->interval.lo, b->interval.hi}) {
            csv.add(epochs_text(v, plan.max_epochs));
          }
        }
        for (const Bootstrap* b : {&s->median_seconds, &s->p90_seconds}) {
          for (const double v : {b->value, b->interval.lo, b->interval.hi})
            csv.add(seconds_text(v));
        }
      } else {
        constexpr int kIntervalColumns = 14;
        for (int i = 0; i < kIntervalColumns; ++i) csv.add("");
      }
      csv.end_row();
    }
  }
  return csv.text();
}

}  // namespace

namespace {

// Cell (a, d) of the plan with its finished trials' statistics.
LabelledCell labelled_cell(const SweepPlan& plan, const SweepResults& results, std::size_t a,
                           std::size_t d, const std::string& prefix) {
  std::vector<TrialRecord> done;
  for (int t = 0; t < plan.trials; ++t) {
    if (const auto& r = results.at(plan.task_index(a, d, t))) done.push_back(*r);
  }
  LabelledCell c{prefix + plan.algos[a], plan.dts[d], std::nullopt};
  if (!done.empty()) {
    c.stats = cell_stats(done, plan.dts[d], bootstrap_seed(plan.seed, plan.algos[a], c.dt));
  }
  return c;
}

int finished_in_cell(const SweepPlan& plan, const SweepResults& results, std::size_t a,
                     std::size_t d) {
  int n = 0;
  for (int t = 0; t < plan.trials; ++t) n += results.at(plan.task_index(a, d, t)) ? 1 : 0;
  return n;
}

}  // namespace

std::vector<LabelledCell> labelled_cells(const SweepPlan& plan, const SweepResults& results,
                                         const std::string& prefix) {
  std::vector<LabelledCell> out;
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      out.push_back(labelled_cell(plan, results, a, d, prefix));
    }
  }
  return out;
}

const std::vector<LabelledCell>& SummaryCache::cells(const SweepPlan& plan,
                                                     const SweepResults& results) {
  if (cells_.size() != plan.cells()) {
    cells_.assign(plan.cells(), LabelledCell{});
    counts_.assign(plan.cells(), -1);
  }
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      const std::size_t i = plan.cell_index(a, d);
      const int n = finished_in_cell(plan, results, a, d);
      if (n == counts_[i]) continue;
      cells_[i] = labelled_cell(plan, results, a, d, "");
      counts_[i] = n;
    }
  }
  return cells_;
}

std::string format_intervals_markdown(const std::vector<LabelledCell>& cells, int cap) {
  const auto interval = [](const std::string& v, const std::string& lo, const std::string& hi) {
    return v + " [" + lo + ", " + hi + "]";
  };
  const auto epochs = [&](const Bootstrap& b) {
    return interval(epochs_text(b.value, cap), epochs_text(b.interval.lo, cap),
                    epochs_text(b.interval.hi, cap));
  };
  const auto seconds = [&](const Bootstrap& b) {
    const auto text = [](double v) {
      return std::isinf(v) ? std::string("inf") : format_fixed(v, kSecondsDecimals);
    };
    return interval(text(b.value), text(b.interval.lo), text(b.interval.hi));
  };
  std::string out =
      "Over all trials, a failed one (stuck or diverged) counted as beyond the cap of " +
      std::to_string(cap) + " epochs (\">" + std::to_string(cap) +
      "\", or inf seconds, when a statistic falls on one). Brackets: 95% intervals, Wilson "
      "for the success rate, bootstrap (" +
      std::to_string(kBootstrapResamples) +
      " resamples) for the rest. Experience: simulated seconds (steps x dt) to success.\n\n"
      "| algo | dt [s] | successes | success rate | median epochs | p90 epochs | median "
      "experience [s] | p90 experience [s] |\n"
      "|---|---:|---:|---|---|---|---|---|\n";
  for (const auto& c : cells) {
    out += "| " + c.label + " | " + format_double(c.dt) + " | ";
    if (!c.stats) {
      out += "0/0 | – | – | – | – | – |\n";
      continue;
    }
    const CellStats& s = *c.stats;
    out += std::to_string(s.successes) + "/" + std::to_string(s.trials) + " | " +
           interval(format_fixed(static_cast<double>(s.successes) / s.trials, kRateDecimals),
                    format_fixed(s.success_rate.lo, kRateDecimals),
                    format_fixed(s.success_rate.hi, kRateDecimals)) +
           " | " + epochs(s.median_epochs) + " | " + epochs(s.p90_epochs) + " | " +
           seconds(s.median_seconds) + " | " + seconds(s.p90_seconds) + " |\n";
  }
  return out;
}

std::string format_comparison_markdown(const std::vector<LabelledCell>& cells,
                                       const std::string& baseline, int cap) {
  const auto rows = comparison_rows(cells, baseline, cap);
  if (rows.empty()) return "";
  std::string out =
      "Against " + baseline + ": median ratio = median epochs of " + baseline +
      " / median epochs of the algorithm, over all trials (> 1: the algorithm needs fewer "
      "epochs; < or >: a median beyond the cap, taken at the cap), with its 95% bootstrap "
      "interval; p: two-sided Fisher exact test of the success counts.\n\n"
      "| dt [s] | algo | median ratio [95% CI] | successes | " +
      baseline +
      " successes | Fisher p |\n"
      "|---:|---|---|---:|---:|---:|\n";
  for (const auto& r : rows) {
    const CellStats& a = *r.algo->stats;
    const CellStats& b = *r.baseline->stats;
    out += "| " + format_double(r.dt) + " | " + r.algo->label + " | " +
           dash_if_empty(bounded_text(r.cmp.ratio, kShortDigits));
    if (r.cmp.ratio_lo) {
      out += " [" + bounded_text(r.cmp.ratio_lo, kShortDigits) + ", " +
             bounded_text(r.cmp.ratio_hi, kShortDigits) + "]";
    }
    out += " | " + std::to_string(a.successes) + "/" + std::to_string(a.trials) + " | " +
           std::to_string(b.successes) + "/" + std::to_string(b.trials) + " | " +
           format_significant(r.cmp.fisher_p, kShortDigits) + " |\n";
  }
  return out;
}

std::string format_comparison_csv(const std::vector<LabelledCell>& cells,
                                  const std::string& baseline, int cap) {
  CsvTable csv(columns(kComparisonHeader));
  for (const auto& r : comparison_rows(cells, baseline, cap)) {
    const CellStats& a = *r.algo->stats;
    const CellStats& b = *r.baseline->stats;
    csv.add(r.dt).add(r.algo->label).add(baseline);
    csv.add(bounded_text(r.cmp.ratio)).add(bounded_text(r.cmp.ratio_lo));
    csv.add(bounded_text(r.cmp.ratio_hi));
    csv.add(a.successes).add(a.trials).add(b.successes).add(b.trials);
    csv.add(format_significant(r.cmp.fisher_p, kStatDigits));
    csv.end_row();
  }
  return csv.text();
}

std::string format_comparison_csv(const SweepPlan& plan, const SweepResults& results,
                                  const std::string& baseline) {
  return format_comparison_csv(labelled_cells(plan, results), resolve_baseline(plan, baseline),
                               plan.max_epochs);
}

namespace {

std::string summary_markdown(const SweepPlan& plan, const SweepResults& results,
                             const std::vector<LabelledCell>& stats, const std::string& baseline) {
  const auto cells = summarize_cells(plan, results);
  const auto dash = [](const std::optional<double>& v) { return v ? format_stat(v) : "–"; };
  std::string out = format_intervals_markdown(stats, plan.max_epochs) + "\n";
  const std::string cmp =
      format_comparison_markdown(stats, resolve_baseline(plan, baseline), plan.max_epochs);
  if (!cmp.empty()) out += cmp + "\n";
  out +=
      "Epochs to success over successful trials only (p10 / median / p90: linear "
      "interpolation).\n\n"
      "| algo | dt [s] | successes | median | p10 | p90 | mean | diverged |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      const CellSummary& c = cells[plan.cell_index(a, d)];
      out += "| " + plan.algos[a] + " | " + format_double(plan.dts[d]) + " | " +
             std::to_string(c.successes) + "/" + std::to_string(c.trials) + " | " +
             dash(c.median_epochs) + " | " + dash(c.p10_epochs) + " | " + dash(c.p90_epochs) +
             " | " + dash(c.mean_epochs) + " | " + std::to_string(c.diverged) + " |\n";
    }
  }
  return out;
}

}  // namespace

std::string format_summary_csv(const SweepPlan& plan, const SweepResults& results) {
  return summary_csv(plan, results, labelled_cells(plan, results));
}

std::string format_summary_markdown(const SweepPlan& plan, const SweepResults& results,
                                    const std::string& baseline) {
  return summary_markdown(plan, results, labelled_cells(plan, results), baseline);
}

SummaryFiles format_summary_files(const SweepPlan& plan, const SweepResults& results,
                                  const std::string& baseline, SummaryCache* cache) {
  std::vector<LabelledCell> computed;
  if (cache == nullptr) computed = labelled_cells(plan, results);
  const std::vector<LabelledCell>& stats =
      cache != nullptr ? cache->cells(plan, results) : computed;
  const std::string ref = resolve_baseline(plan, baseline);
  return {summary_csv(plan, results, stats), summary_markdown(plan, results, stats, ref),
          format_comparison_csv(stats, ref, plan.max_epochs)};
}

std::pair<std::size_t, TrialRecord> parse_trials_row(const SweepPlan& plan, std::string_view line,
                                                     bool legacy, const std::string& where) {
  const std::size_t n_columns = legacy ? kLegacyColumns : kColumns;
  const auto f = split(strip_cr(line), ',');
  if (f.size() != n_columns) {
    throw UsageError(where + "expected " + std::to_string(n_columns) + " columns, got " +
                     std::to_string(f.size()));
  }
  const auto algo_it = std::find(plan.algos.begin(), plan.algos.end(), f[0]);
  if (algo_it == plan.algos.end()) {
    throw UsageError(where + "algo '" + excerpt(f[0]) + "' is not in this sweep");
  }
  double dt = 0.0;
  if (!parse_number(f[1], dt)) throw UsageError(where + "bad dt '" + excerpt(f[1]) + "'");
  const auto dt_it = std::find(plan.dts.begin(), plan.dts.end(), dt);
  if (dt_it == plan.dts.end()) {
    throw UsageError(where + "dt " + excerpt(f[1]) + " is not in this sweep");
  }
  int trial = 0;
  if (!parse_number(f[2], trial) || trial < 0 || trial >= plan.trials) {
    throw UsageError(where + "trial '" + excerpt(f[2]) + "' is not in 0.." +
                     std::to_string(plan.trials - 1));
  }
  std::uint64_t seed = 0;
  const std::uint64_t want = trial_seed(plan.seed, *algo_it, dt, trial);
  if (!parse_number(f[3], seed) || seed != want) {
    throw UsageError(where + "seed '" + excerpt(f[3]) + "' is not this sweep's seed " +
                     std::to_string(want) + " for that trial");
  }
  const std::size_t idx =
      plan.task_index(static_cast<std::size_t>(algo_it - plan.algos.begin()),
                      static_cast<std::size_t>(dt_it - plan.dts.begin()), trial);
  return {idx, parse_record(f, legacy, where)};
}

SweepResults parse_trials_csv(const SweepPlan& plan, std::string_view text,
                              const std::string& file) {
  SweepResults results(plan.tasks());
  auto lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  const bool legacy = !lines.empty() && strip_cr(lines[0]) == kLegacyTrialsHeader;
  if (lines.empty() || (strip_cr(lines[0]) != kTrialsHeader && !legacy)) {
    throw UsageError(file + ": not a trials.csv (expected header " + kTrialsHeader + ")");
  }
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const std::string where = file + " line " + std::to_string(li + 1) + ": ";
    const auto [idx, o] = parse_trials_row(plan, lines[li], legacy, where);
    if (results[idx]) throw UsageError(where + "trial listed twice");
    results[idx] = o;
  }
  return results;
}

std::vector<StoredTrial> parse_stored_trials(std::string_view text, const std::string& file) {
  auto lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  const bool legacy = !lines.empty() && strip_cr(lines[0]) == kLegacyTrialsHeader;
  if (lines.empty() || (strip_cr(lines[0]) != kTrialsHeader && !legacy)) {
    throw UsageError(file + ": not a trials.csv (expected header " + kTrialsHeader + ")");
  }
  const std::size_t n_columns = legacy ? kLegacyColumns : kColumns;
  std::vector<StoredTrial> rows;
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const std::string where = file + " line " + std::to_string(li + 1) + ": ";
    const auto f = split(strip_cr(lines[li]), ',');
    if (f.size() != n_columns) {
      throw UsageError(where + "expected " + std::to_string(n_columns) + " columns, got " +
                       std::to_string(f.size()));
    }
    StoredTrial t;
    if (f[0].empty()) throw UsageError(where + "empty algo");
    t.algo = std::string(f[0]);
    if (!parse_number(f[1], t.dt) || !std::isfinite(t.dt) || !(t.dt > 0.0)) {
      throw UsageError(where + "bad dt '" + excerpt(f[1]) + "'");
    }
    if (!parse_number(f[2], t.trial) || t.trial < 0) {
      throw UsageError(where + "bad trial '" + excerpt(f[2]) + "'");
    }
    if (!parse_number(f[3], t.seed)) throw UsageError(where + "bad seed '" + excerpt(f[3]) + "'");
    t.record = parse_record(f, legacy, where);
    rows.push_back(std::move(t));
  }
  return rows;
}

}  // namespace cac::tasks
