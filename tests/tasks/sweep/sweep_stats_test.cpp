// Tests of tasks/sweep/sweep_stats.cpp: type-7 quantiles on hand-computed samples, the cell summary
// over successful trials only, and the intervals against closed forms (Wilson, hypergeometric
// sums, the exact bootstrap distribution of an order statistic).
#include "cac/tasks/sweep/sweep_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sweep_fixture.h"

namespace cac::tasks {
namespace {

using namespace cac::tasks::sweep_test_support;  // NOLINT(google-build-using-namespace)

TEST(SweepQuantile, LinearInterpolationOnHandComputedSamples) {
  // x = 1 2 3 4: h = 3p. p10 -> h = 0.3 -> 1.3; median -> h = 1.5 -> 2.5; p90 -> h = 2.7 -> 3.7.
  const std::vector<double> x{4, 1, 3, 2};  // unsorted on purpose
  EXPECT_DOUBLE_EQ(quantile(x, 0.10), 1.3);
  EXPECT_DOUBLE_EQ(quantile(x, 0.50), 2.5);
  EXPECT_DOUBLE_EQ(quantile(x, 0.90), 3.7);
  EXPECT_DOUBLE_EQ(quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(x, 1.0), 4.0);
  // Odd n: the median is the middle order statistic. 10 20 30 40 1000: p90 -> h = 3.6 ->
  // 40 + 0.6 * 960 = 616 (heavy tails reach the p90, as epochs do).
  const std::vector<double> y{10, 1000, 30, 20, 40};
  EXPECT_DOUBLE_EQ(quantile(y, 0.5), 30.0);
  EXPECT_DOUBLE_EQ(quantile(y, 0.1), 14.0);  // h = 0.4 -> 10 + 0.4 * 10
  EXPECT_DOUBLE_EQ(quantile(y, 0.9), 616.0);
  // One value: every quantile is that value.
  EXPECT_DOUBLE_EQ(quantile({7}, 0.1), 7.0);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.9), 7.0);
  EXPECT_THROW(quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(quantile({1.0}, 1.5), std::invalid_argument);
}

TEST(SweepSummary, EpochStatisticsAreOverSuccessesOnly) {
  std::vector<TrialRecord> outs;
  for (int e : {16, 12, 30, 14}) {
    TrialRecord o;
    o.outcome = TrialOutcome::Success;
    o.epochs_to_success = e;
    o.epochs = e;
    outs.push_back(o);
  }
  TrialRecord fail;
  fail.epochs = 40000;  // must not enter the epoch statistics
  outs.push_back(fail);
  const CellSummary s = summarize(outs);
  EXPECT_EQ(s.trials, 5);
  EXPECT_EQ(s.successes, 4);
  EXPECT_EQ(s.diverged, 0);
  EXPECT_DOUBLE_EQ(*s.success_rate, 0.8);
  EXPECT_DOUBLE_EQ(*s.mean_epochs, 18.0);
  // sorted 12 14 16 30: median h = 1.5 -> 15; p10 h = 0.3 -> 12.6; p90 h = 2.7 -> 16 + 0.7*14.
  EXPECT_DOUBLE_EQ(*s.median_epochs, 15.0);
  EXPECT_DOUBLE_EQ(*s.p10_epochs, 12.6);
  EXPECT_DOUBLE_EQ(*s.p90_epochs, 25.8);

  const CellSummary none = summarize({fail});
  EXPECT_EQ(none.successes, 0);
  EXPECT_DOUBLE_EQ(*none.success_rate, 0.0);
  EXPECT_FALSE(none.median_epochs.has_value());
  EXPECT_FALSE(summarize({}).success_rate.has_value());
}

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SweepWilson, ClosedFormValues) {
  // k = 0: the interval is [0, z²/(n + z²)]. n = 20: 3.8415 / 23.8415.
  const double z2 = kZ95 * kZ95;
  Interval i = wilson_interval(0, 20);
  EXPECT_DOUBLE_EQ(i.lo, 0.0);
  EXPECT_NEAR(i.hi, z2 / (20 + z2), 1e-15);
  // k = n: the mirror image.
  i = wilson_interval(20, 20);
  EXPECT_NEAR(i.lo, 20 / (20 + z2), 1e-15);
  EXPECT_DOUBLE_EQ(i.hi, 1.0);
  // k = 10, n = 20: symmetric about 1/2, half-width z sqrt(1/80 + z²/1600) / (1 + z²/20).
  i = wilson_interval(10, 20);
  const double half = kZ95 * std::sqrt(0.25 / 20 + z2 / 1600) / (1 + z2 / 20);
  EXPECT_NEAR(i.lo, 0.5 - half, 1e-15);
  EXPECT_NEAR(i.hi, 0.5 + half, 1e-15);
  // Published value (Newcombe 1998, table I): 81/263 -> 0.2553 .. 0.3662.
  i = wilson_interval(81, 263);
  EXPECT_NEAR(i.lo, 0.2553, 5e-5);
  EXPECT_NEAR(i.hi, 0.3662, 5e-5);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilson_interval(0, 0), std::invalid_argument);
}

TEST(SweepFisher, HandComputedHypergeometricSums) {
  // 3/3 against 0/3: margins 3 successes of 6; P(x) = C(3,x) C(3,3-x) / C(6,3) = 1, 9, 9, 1
  // over 20. Tables as improbable as x = 3: x = 0 and 3, so p = 2/20.
  EXPECT_NEAR(fisher_exact_two_sided(3, 3, 0, 3), 0.1, 1e-12);
  EXPECT_NEAR(fisher_exact_two_sided(0, 3, 3, 3), 0.1, 1e-12);
  // 2/3 against 1/3: P = 9/20 is the largest: every table counts, p = 1.
  EXPECT_NEAR(fisher_exact_two_sided(2, 3, 1, 3), 1.0, 1e-12);
  // 5/5 against 1/5: 6 successes of 10; P(x) = C(5,x) C(5,6-x) / 210 for x = 1..5:
  // 5, 50, 100, 50, 5. Observed x = 5 (p 5/210): x = 1 and 5 -> 10/210.
  EXPECT_NEAR(fisher_exact_two_sided(5, 5, 1, 5), 10.0 / 210.0, 1e-12);
  // 20/20 against 15/20: 35 of 40; P(x) = C(20,x) C(20,35-x) / C(40,35) for x = 15..20,
  // symmetric; the observed x = 20 ties x = 15: p = 2 C(20,15) / C(40,35) = 31008 / 658008.
  EXPECT_NEAR(fisher_exact_two_sided(20, 20, 15, 20), 2.0 * 15504.0 / 658008.0, 1e-12);
  // No information: all successes or all failures in both.
  EXPECT_DOUBLE_EQ(fisher_exact_two_sided(4, 4, 7, 7), 1.0);
  EXPECT_DOUBLE_EQ(fisher_exact_two_sided(0, 4, 0, 7), 1.0);
  EXPECT_THROW(fisher_exact_two_sided(5, 4, 0, 4), std::invalid_argument);
}

TEST(SweepQuantile, FailuresCountAsBeyondTheCap) {
  // 10 20 30 inf: median h = 1.5 -> 25; p90 h = 2.7 touches inf -> inf; p = 2/3 exactly 30.
  const std::vector<double> x{kInf, 10, 30, 20};
  EXPECT_DOUBLE_EQ(quantile_with_failures(x, 0.5), 25.0);
  EXPECT_TRUE(std::isinf(quantile_with_failures(x, 0.9)));
  EXPECT_DOUBLE_EQ(quantile_with_failures(x, 2.0 / 3.0), 30.0);
  // Two failures of four: the median interpolates into a failure.
  EXPECT_TRUE(std::isinf(quantile_with_failures({1, 2, kInf, kInf}, 0.5)));
  EXPECT_TRUE(std::isinf(quantile_with_failures({kInf, kInf}, 0.0)));
  // Without failures it is quantile().
  EXPECT_DOUBLE_EQ(quantile_with_failures({12, 14, 16, 30}, 0.9), 25.8);
}

TEST(SweepBootstrap, DeterministicAndContainsTheStatistic) {
  const std::vector<double> x{12, 14, 15, 16, 18, 22, 30, 41, 55, 300, 1200, kInf};
  const Bootstrap a = bootstrap_quantile(x, 0.5, 99);
  const Bootstrap b = bootstrap_quantile(x, 0.5, 99);
  EXPECT_EQ(a.replicates, b.replicates);
  EXPECT_EQ(a.interval.lo, b.interval.lo);
  EXPECT_EQ(a.interval.hi, b.interval.hi);
  EXPECT_EQ(static_cast<int>(a.replicates.size()), kBootstrapResamples);
  EXPECT_DOUBLE_EQ(a.value, 26.0);  // h = 5.5: (22 + 30) / 2
  EXPECT_LE(a.interval.lo, a.value);
  EXPECT_GE(a.interval.hi, a.value);
  EXPECT_NE(bootstrap_quantile(x, 0.5, 100).replicates, a.replicates);
  // Every replicate is a possible resample quantile: within the sample's range.
  EXPECT_GE(a.replicates.front(), 12.0);
  // p95 (h = 10.45) touches the failure at the top: the statistic and its upper end are
  // infinite, its lower end finite (most resamples hold fewer high values).
  const Bootstrap p95 = bootstrap_quantile(x, 0.95, 5);
  EXPECT_TRUE(std::isinf(p95.value));
  EXPECT_TRUE(std::isinf(p95.interval.hi));
  EXPECT_TRUE(std::isfinite(p95.interval.lo));
}

TEST(SweepBootstrap, AllEqualSamplesGiveAZeroWidthInterval) {
  const Bootstrap b = bootstrap_quantile(std::vector<double>(17, 40.0), 0.5, 3);
  EXPECT_EQ(b.interval.lo, 40.0);
  EXPECT_EQ(b.interval.hi, 40.0);
  const Bootstrap f = bootstrap_quantile(std::vector<double>(5, kInf), 0.9, 3);
  EXPECT_TRUE(std::isinf(f.value) && std::isinf(f.interval.lo) && std::isinf(f.interval.hi));
  const Bootstrap one = bootstrap_quantile({7.0}, 0.5, 3);
  EXPECT_EQ(one.interval.lo, 7.0);
  EXPECT_EQ(one.interval.hi, 7.0);
  EXPECT_THROW(bootstrap_quantile({}, 0.5, 3), std::invalid_argument);
}

// The order-statistic draw must give the distribution of drawing n indices per resample.
// n = 5, median = the 3rd of 5 resampled values: P(median <= x_j) = P(Bin(5, (j+1)/5) >= 3).
TEST(SweepBootstrap, MatchesTheExactResampleDistribution) {
  const std::vector<double> x{1, 2, 3, 4, 5};
  constexpr int kResamples = 200000;
  const Bootstrap b = bootstrap_quantile(x, 0.5, 11, kResamples);
  const auto binom_at_least = [](int n, double p, int k) {
    double s = 0.0;
    for (int i = k; i <= n; ++i) {
      s += std::tgamma(n + 1.0) / (std::tgamma(i + 1.0) * std::tgamma(n - i + 1.0)) *
           std::pow(p, i) * std::pow(1 - p, n - i);
    }
    return s;
  };
  for (int j = 0; j < 5; ++j) {
    const double want = binom_at_least(5, (j + 1) / 5.0, 3);
    int count = 0;
    for (double r : b.replicates) count += r <= x[static_cast<std::size_t>(j)] ? 1 : 0;
    const double got = static_cast<double>(count) / kResamples;
    const double sigma = std::sqrt(want * (1 - want) / kResamples);
    EXPECT_NEAR(got, want, 5 * sigma + 1e-12) << "j = " << j;
  }
  // n = 2, median = mean of the two draws: 0 with prob. 1/4, 0.5 with 1/2, 1 with 1/4 (this
  // exercises the draw of the next order statistic).
  const Bootstrap two = bootstrap_quantile({0.0, 1.0}, 0.5, 12, kResamples);
  int zeros = 0;
  int halves = 0;
  for (double r : two.replicates) {
    zeros += r == 0.0 ? 1 : 0;
    halves += r == 0.5 ? 1 : 0;
  }
  const double s4 = std::sqrt(0.25 * 0.75 / kResamples);
  const double s2 = std::sqrt(0.25 / kResamples);
  EXPECT_NEAR(static_cast<double>(zeros) / kResamples, 0.25, 5 * s4);
  EXPECT_NEAR(static_cast<double>(halves) / kResamples, 0.5, 5 * s2);
}

TEST(SweepBootstrap, PercentileIntervalRoundsOutwards) {
  // 0..100: 2.5% of 100 = 2.5 -> 2 (down), 97.5 -> 98 (up).
  std::vector<double> r;
  for (int i = 100; i >= 0; --i) r.push_back(i);
  const Interval i = percentile_interval(r);
  EXPECT_EQ(i.lo, 2.0);
  EXPECT_EQ(i.hi, 98.0);
}

std::vector<TrialRecord> cell(const std::vector<int>& epochs, int failures, long long steps) {
  std::vector<TrialRecord> out;
  for (int e : epochs) {
    TrialRecord o;
    o.outcome = TrialOutcome::Success;
    o.epochs_to_success = e;
    o.epochs = e;
    o.steps = steps * e;
    out.push_back(o);
  }
  for (int i = 0; i < failures; ++i) {
    TrialRecord o;
    o.epochs = 100;
    o.steps = steps * 100;
    out.push_back(o);
  }
  return out;
}

TEST(SweepCellStats, OverAllTrialsWithSecondsOfExperience) {
  // 10 20 30 + one failure, 50 steps per epoch at dt 0.02 = 1 s per epoch.
  const CellStats c = cell_stats(cell({30, 10, 20}, 1, 50), 0.02, 4);
  EXPECT_EQ(c.trials, 4);
  EXPECT_EQ(c.successes, 3);
  EXPECT_DOUBLE_EQ(c.median_epochs.value, 25.0);
  EXPECT_TRUE(std::isinf(c.p90_epochs.value));
  EXPECT_NEAR(c.median_seconds.value, 25.0, 1e-9);  // steps x dt = epochs here
  EXPECT_NEAR(c.success_rate.lo, wilson_interval(3, 4).lo, 0.0);
  // Seeded per cell: the same seed gives the same intervals.
  EXPECT_EQ(cell_stats(cell({30, 10, 20}, 1, 50), 0.02, 4).median_epochs.replicates,
            c.median_epochs.replicates);
  EXPECT_NE(bootstrap_seed(1, "cac", 0.02), bootstrap_seed(1, "pg", 0.02));
  EXPECT_NE(bootstrap_seed(1, "cac", 0.02), bootstrap_seed(1, "cac", 0.01));
  EXPECT_NE(bootstrap_seed(1, "cac", 0.02), bootstrap_seed(2, "cac", 0.02));
}

TEST(SweepCompare, MedianRatioConventionAndCensoring) {
  constexpr int kCap = 100;
  const CellStats slow = cell_stats(cell({40, 40, 40, 40, 40}, 0, 10), 0.01, 1);
  const CellStats fast = cell_stats(cell({10, 10, 10, 10, 10}, 0, 10), 0.01, 2);
  // reference / algo: the faster algorithm gets 4, and an all-equal pair a zero-width interval.
  CellComparison c = compare_cells(slow, fast, kCap);
  ASSERT_TRUE(c.ratio && c.ratio_lo && c.ratio_hi);
  EXPECT_DOUBLE_EQ(c.ratio->value, 4.0);
  EXPECT_EQ(c.ratio->side, Bounded::Side::Exact);
  EXPECT_DOUBLE_EQ(c.ratio_lo->value, 4.0);
  EXPECT_DOUBLE_EQ(c.ratio_hi->value, 4.0);
  EXPECT_DOUBLE_EQ(c.fisher_p, 1.0);
  EXPECT_DOUBLE_EQ(compare_cells(fast, slow, kCap).ratio->value, 0.25);
  // An algorithm whose median is beyond the cap: ratio < 40 / 100.
  const CellStats failing = cell_stats(cell({20}, 4, 10), 0.01, 3);
  c = compare_cells(slow, failing, kCap);
  EXPECT_DOUBLE_EQ(c.ratio->value, 0.4);
  EXPECT_EQ(c.ratio->side, Bounded::Side::Below);
  EXPECT_NEAR(c.fisher_p, fisher_exact_two_sided(1, 5, 5, 5), 1e-15);
  EXPECT_EQ(compare_cells(failing, slow, kCap).ratio->side, Bounded::Side::Above);
  // Both beyond the cap: no ratio.
  EXPECT_FALSE(compare_cells(failing, failing, kCap).ratio.has_value());
}

// The bootstrap of a mean: the sample mean itself; an interval around it, degenerate on a
// constant sample; the replicates' mean close to the sample mean (the bootstrap distribution is
// centred on it: within 5 standard errors sigma / sqrt(n R)); their spread the standard error
// sigma / sqrt(n) (population sigma) within 5%; deterministic in the seed.
TEST(SweepBootstrapMean, CentredOnTheSampleMeanWithItsStandardError) {
  std::vector<double> v;
  for (int i = 0; i < 40; ++i) v.push_back(i % 4 == 0 ? -1.0 : 0.0);  // p = 1/4
  const Bootstrap b = bootstrap_mean(v, 7);
  EXPECT_DOUBLE_EQ(b.value, -0.25);
  EXPECT_LE(b.interval.lo, b.value);
  EXPECT_GE(b.interval.hi, b.value);
  ASSERT_EQ(b.replicates.size(), static_cast<std::size_t>(kBootstrapResamples));
  double mean = 0.0;
  for (double r : b.replicates) mean += r;
  mean /= static_cast<double>(b.replicates.size());
  double var = 0.0;
  for (double r : b.replicates) var += (r - mean) * (r - mean);
  var /= static_cast<double>(b.replicates.size());
  const double se = std::sqrt(0.25 * 0.75 / 40.0);
  EXPECT_NEAR(mean, -0.25, 5.0 * se / std::sqrt(static_cast<double>(kBootstrapResamples)));
  EXPECT_NEAR(std::sqrt(var), se, 0.05 * se);
  const Bootstrap again = bootstrap_mean(v, 7);
  EXPECT_EQ(again.replicates, b.replicates);
  EXPECT_NE(bootstrap_mean(v, 8).replicates, b.replicates);
  const Bootstrap flat = bootstrap_mean(std::vector<double>(9, 3.5), 1);
  EXPECT_EQ(flat.interval.lo, 3.5);
  EXPECT_EQ(flat.interval.hi, 3.5);
  EXPECT_THROW(bootstrap_mean({}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace cac::tasks
