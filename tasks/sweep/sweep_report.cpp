// summary.csv, summary.md and comparison.csv written through CsvTable, and the interval and
// comparison tables over labelled cells (a sweep's, or several folders' for `cac compare`).
#include "cac/tasks/sweep/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "cac/base/csv.h"
#include "cac/base/number.h"
#include "cac/tasks/sweep/sweep_seeds.h"
#include "cac/tasks/sweep/sweep_stats.h"

namespace cac::tasks {

namespace {

constexpr const char* kSummaryHeader =
    "algo,dt,trials,successes,success_rate,mean_epochs,median_epochs,p10_epochs,p90_epochs,"
    "diverged,success_rate_lo,success_rate_hi,median_all_epochs,median_all_epochs_lo,"
    "median_all_epochs_hi,p90_all_epochs,p90_all_epochs_lo,p90_all_epochs_hi,median_seconds,"
    "median_seconds_lo,median_seconds_hi,p90_seconds,p90_seconds_lo,p90_seconds_hi";
constexpr const char* kComparisonHeader =
    "dt,algo,baseline,median_ratio,median_ratio_lo,median_ratio_hi,algo_successes,algo_trials,"
    "baseline_successes,baseline_trials,fisher_p";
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

std::string format_stat(const std::optional<double>& v) {
  return v ? format_significant(*v, kStatDigits) : std::string();
}

}  // namespace

namespace {

std::string summary_csv(const SweepPlan& plan, const SweepResults& results,
                        const std::vector<LabelledCell>& stats) {
  const auto cells = summarize_cells(plan, results);
  CsvTable csv = CsvTable::with_header(kSummaryHeader);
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
  CsvTable csv = CsvTable::with_header(kComparisonHeader);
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

}  // namespace cac::tasks
