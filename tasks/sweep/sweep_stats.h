// Statistics of a sweep's cells: success counts and rates, the quantiles of epochs to success
// over the successful trials (epochs are bimodal: a mean alone would mislead), and the
// comparisons with 95% intervals (Wilson, bootstrap, Fisher exact) that docs/results.md uses.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "cac/tasks/sweep/sweep_plan.h"

namespace cac::tasks {

// p-th quantile (p in [0, 1]) of `values` by linear interpolation between order statistics
// (Hyndman & Fan type 7, numpy's default): with x sorted ascending and h = (n - 1) p,
// q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). Median = quantile 0.5.
// Throws std::invalid_argument on an empty input or p outside [0, 1].
double quantile(std::vector<double> values, double p);

// Statistics of one (algo, dt) cell over its finished trials; epoch statistics are over the
// successful trials' epochs_to_success and empty when there are none.
struct CellSummary {
  int trials = 0;
  int successes = 0;
  int diverged = 0;                    // failed trials whose learner diverged
  std::optional<double> success_rate;  // empty when trials == 0
  std::optional<double> mean_epochs;
  std::optional<double> median_epochs;
  std::optional<double> p10_epochs;
  std::optional<double> p90_epochs;
};
CellSummary summarize(const std::vector<TrialRecord>& records);

// Summaries of every cell, index plan.cell_index(algo, dt).
std::vector<CellSummary> summarize_cells(const SweepPlan& plan, const SweepResults& results);

// ---- Intervals and tests (docs/sweep.md "Comparisons") ----

// Two-sided 95%: the normal quantile z_{0.975}, and bootstrap percentiles 2.5 and 97.5.
inline constexpr double kZ95 = 1.959963984540054;
inline constexpr double kIntervalTail = 0.025;
// Bootstrap resamples per statistic: the interval's endpoints then move by well under a
// trial's worth between seeds; the cost is independent of the trial count (bootstrap_quantile).
inline constexpr int kBootstrapResamples = 10000;

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// Wilson score interval of a success probability from k successes in n trials (n >= 1,
// 0 <= k <= n): (p + z²/2n ± z sqrt(p(1-p)/n + z²/4n²)) / (1 + z²/n), clipped to [0, 1].
// Throws std::invalid_argument otherwise.
Interval wilson_interval(int k, int n, double z = kZ95);

// Two-sided Fisher exact test of k1/n1 against k2/n2 successes: the sum of the hypergeometric
// probabilities (margins fixed) of every table no more probable than the observed one (with a
// relative tolerance of 1e-7, as R and SciPy). 1 when both groups are all successes or all
// failures. Throws std::invalid_argument for counts outside 0 <= k <= n or n < 1.
double fisher_exact_two_sided(int k1, int n1, int k2, int n2);

// quantile() over a sample that may hold +infinity (a failed trial: beyond the cap); the
// interpolation is the same, and a quantile that touches an infinite order statistic with a
// non-zero weight is +infinity.
double quantile_with_failures(std::vector<double> values, double p);

// A sample statistic with its bootstrap replicates (sorted ascending) and percentile interval.
struct Bootstrap {
  double value = 0.0;
  Interval interval;
  std::vector<double> replicates;
};

// The type-7 p-quantile of `values` (which may hold +infinity) and its bootstrap distribution:
// `resamples` resamples of size n drawn with replacement, each one's p-quantile. Exact in
// distribution to drawing n indices per resample, but drawn in O(1) per resample: the order
// statistics a quantile needs are those of n uniform draws (a Beta variate and the next
// order statistic above it), so the cost does not grow with the trial count. The interval is
// the replicates' 2.5th percentile (rounded down) to 97.5th (rounded up), as docs/data's
// scripts. Deterministic in `seed`. Throws std::invalid_argument on an empty sample.
Bootstrap bootstrap_quantile(std::vector<double> values, double p, std::uint64_t seed,
                             int resamples = kBootstrapResamples);

// The mean of `values` and its percentile bootstrap: `resamples` resamples of size n drawn with
// replacement (indices uniform from an Rng seeded with `seed`), each one's mean; the interval as
// percentile_interval's. Deterministic in `seed`. Throws std::invalid_argument on an empty
// sample.
Bootstrap bootstrap_mean(const std::vector<double>& values, std::uint64_t seed,
                         int resamples = kBootstrapResamples);

// The percentile interval of bootstrap replicates (any order): the 2.5th percentile rounded
// down to an order statistic, the 97.5th rounded up. Throws on an empty input.
Interval percentile_interval(std::vector<double> replicates);

// A value that may be a bound: a median ratio where one median is beyond the cap is computed
// with the cap in its place, and is then only an upper (Below: the true value is smaller) or
// lower (Above) bound.
struct Bounded {
  enum class Side { Exact, Below, Above };
  double value = 0.0;
  Side side = Side::Exact;
};

// Statistics of one cell over all its finished trials, a failure counted as +infinity
// ("beyond the cap"): epochs to success, and simulated seconds of experience to success
// (steps x dt of the whole trial, the winning epochs included).
struct CellStats {
  int trials = 0;
  int successes = 0;
  int diverged = 0;
  Interval success_rate;  // Wilson 95%
  Bootstrap median_epochs;
  Bootstrap p90_epochs;
  Bootstrap median_seconds;
  Bootstrap p90_seconds;
};

// The bootstrap seed of a cell: derive_seed of the sweep seed, a domain tag, the algorithm and
// dt, so a folder gives the same intervals in its summary and in `cac compare`.
std::uint64_t bootstrap_seed(std::uint64_t sweep_seed, std::string_view algo, double dt);

// CellStats of `records` (at least one) at time step `dt`, bootstraps seeded from `seed`.
CellStats cell_stats(const std::vector<TrialRecord>& records, double dt, std::uint64_t seed);

// One algorithm against the reference at one dt. ratio = median(reference) / median(algo)
// of epochs to success over all trials: > 1 means the algorithm needs fewer epochs. Censored
// medians take `cap` (max_epochs); empty when both are censored. Its interval pairs the two
// cells' bootstrap replicates (independent resamples), dropping pairs censored on both sides.
struct CellComparison {
  std::optional<Bounded> ratio;
  std::optional<Bounded> ratio_lo;
  std::optional<Bounded> ratio_hi;
  double fisher_p = 1.0;  // two-sided, on successes / trials
};
CellComparison compare_cells(const CellStats& reference, const CellStats& algo, int cap);

}  // namespace cac::tasks
