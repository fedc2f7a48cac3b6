// Type-7 quantiles, the per-cell summary of a sweep, and its intervals: Wilson, bootstrap
// (drawn through order statistics), Fisher exact, the median ratio.
#include "cac/tasks/sweep/sweep_stats.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "cac/base/rng.h"

namespace cac::tasks {

namespace {
constexpr double kP10 = 0.10;
constexpr double kMedian = 0.50;
constexpr double kP90 = 0.90;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Tags separating the bootstrap streams from any other use of derive_seed, one per statistic.
constexpr std::uint64_t kBootstrapDomain = 0x424F4F54ULL;  // "BOOT"
enum class BootStat : std::uint64_t { MedianEpochs, P90Epochs, MedianSeconds, P90Seconds };
// Tables whose probability is within this relative distance of the observed one count as
// "as probable" (floating-point ties of symmetric tables), as in R's fisher.test and SciPy.
constexpr double kFisherTolerance = 1e-7;

// Interpolation between two order statistics that may be +infinity (no 0 * inf).
double interpolate(double lo, double hi, double frac) {
  if (frac == 0.0) return lo;
  if (std::isinf(hi)) return kInf;
  return lo + frac * (hi - lo);
}

// Gamma(shape >= 1, 1) variate (Marsaglia & Tsang 2000), from the project's generator so the
// stream does not depend on the standard library.
double gamma_variate(double shape, Rng& rng) {
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  while (true) {
    double x = 0.0;
    double v = 0.0;
    do {
      x = rng.normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = 1.0 - rng.uniform();  // (0, 1]
    if (std::log(u) < 0.5 * x * x + d - d * v + d * std::log(v)) return d * v;
  }
}

// The k-th smallest (1-based) of n uniform [0, 1) draws: Beta(k, n + 1 - k).
double uniform_order_statistic(int k, int n, Rng& rng) {
  const double a = gamma_variate(k, rng);
  const double b = gamma_variate(n + 1 - k, rng);
  return a / (a + b);
}

std::size_t index_of(double u, std::size_t n) {
  return std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
}

double log_choose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

// A ratio of two medians where either may be +infinity (beyond `cap`): the cap in its place.
std::optional<Bounded> median_ratio(double reference, double algo, double cap) {
  const bool ref_out = std::isinf(reference);
  const bool algo_out = std::isinf(algo);
  if (ref_out && algo_out) return std::nullopt;
  Bounded r;
  r.value = (ref_out ? cap : reference) / (algo_out ? cap : algo);
  if (ref_out) r.side = Bounded::Side::Above;
  if (algo_out) r.side = Bounded::Side::Below;
  return r;
}

}  // namespace

Interval wilson_interval(int k, int n, double z) {
  if (n < 1 || k < 0 || k > n) throw std::invalid_argument("wilson_interval: need 0 <= k <= n");
  const double nn = n;
  const double p = k / nn;
  const double z2 = z * z;
  const double d = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / d;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / d;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double fisher_exact_two_sided(int k1, int n1, int k2, int n2) {
  if (n1 < 1 || n2 < 1 || k1 < 0 || k2 < 0 || k1 > n1 || k2 > n2) {
    throw std::invalid_argument("fisher_exact_two_sided: need 0 <= k <= n, n >= 1");
  }
  const int successes = k1 + k2;
  const int total = n1 + n2;
  const double log_all = log_choose(total, successes);
  const auto prob = [&](int x) {
    return std::exp(log_choose(n1, x) + log_choose(n2, successes - x) - log_all);
  };
  const double observed = prob(k1);
  double p = 0.0;
  for (int x = std::max(0, successes - n2); x <= std::min(n1, successes); ++x) {
    const double px = prob(x);
    if (px <= observed * (1.0 + kFisherTolerance)) p += px;
  }
  return std::min(1.0, p);
}

double quantile_with_failures(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("quantile of an empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile: p outside [0, 1]");
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return interpolate(values[lo], values[hi], h - static_cast<double>(lo));
}

Interval percentile_interval(std::vector<double> replicates) {
  if (replicates.empty()) throw std::invalid_argument("percentile_interval: no replicates");
  std::sort(replicates.begin(), replicates.end());
  const double last = static_cast<double>(replicates.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(kIntervalTail * last));
  const auto hi = static_cast<std::size_t>(std::ceil((1.0 - kIntervalTail) * last));
  return {replicates[lo], replicates[hi]};
}

Bootstrap bootstrap_mean(const std::vector<double>& values, std::uint64_t seed, int resamples) {
  if (values.empty()) throw std::invalid_argument("bootstrap_mean: empty sample");
  const std::size_t n = values.size();
  Bootstrap b;
  double sum = 0.0;
  for (double v : values) sum += v;
  b.value = sum / static_cast<double>(n);
  Rng rng(seed);
  b.replicates.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      // uniform() < 1, so the index is below n; its bias is below n / 2^53.
      s += values[static_cast<std::size_t>(rng.uniform() * static_cast<double>(n))];
    }
    b.replicates.push_back(s / static_cast<double>(n));
  }
  std::sort(b.replicates.begin(), b.replicates.end());
  b.interval = percentile_interval(b.replicates);
  return b;
}

Bootstrap bootstrap_quantile(std::vector<double> values, double p, std::uint64_t seed,
                             int resamples) {
  if (values.empty()) throw std::invalid_argument("bootstrap of an empty sample");
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples < 1");
  std::sort(values.begin(), values.end());
  Bootstrap b;
  b.value = quantile_with_failures(values, p);
  const std::size_t n = values.size();
  const double h = static_cast<double>(n - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const double frac = h - static_cast<double>(lo);
  const bool next = frac > 0.0 && lo + 1 < n;
  const int k = static_cast<int>(lo) + 1;  // 1-based rank of the lower order statistic
  const int ni = static_cast<int>(n);
  Rng rng(seed);
  b.replicates.reserve(static_cast<std::size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    // The resample's order statistics are the sorted sample at the order statistics of n
    // uniform indices; the one above the k-th is the least of the n - k draws above it.
    const double u = uniform_order_statistic(k, ni, rng);
    const double x_lo = values[index_of(u, n)];
    if (!next) {
      b.replicates.push_back(x_lo);
      continue;
    }
    const double v = 1.0 - rng.uniform();  // (0, 1]
    const double u_next = u + (1.0 - u) * (1.0 - std::pow(v, 1.0 / (ni - k)));
    b.replicates.push_back(interpolate(x_lo, values[index_of(u_next, n)], frac));
  }
  std::sort(b.replicates.begin(), b.replicates.end());
  b.interval = percentile_interval(b.replicates);
  return b;
}

std::uint64_t bootstrap_seed(std::uint64_t sweep_seed, std::string_view algo, double dt) {
  return derive_seed(sweep_seed,
                     {kBootstrapDomain, hash_tag(algo), std::bit_cast<std::uint64_t>(dt)});
}

CellStats cell_stats(const std::vector<TrialRecord>& records, double dt, std::uint64_t seed) {
  if (records.empty()) throw std::invalid_argument("cell_stats: no trials");
  CellStats c;
  c.trials = static_cast<int>(records.size());
  std::vector<double> epochs;
  std::vector<double> seconds;
  for (const auto& r : records) {
    const bool ok = r.success() && r.epochs_to_success;
    c.successes += ok ? 1 : 0;
    c.diverged += r.diverged() ? 1 : 0;
    epochs.push_back(ok ? *r.epochs_to_success : kInf);
    seconds.push_back(ok ? static_cast<double>(r.steps) * dt : kInf);
  }
  c.success_rate = wilson_interval(c.successes, c.trials);
  const auto stream = [seed](BootStat s) {
    return derive_seed(seed, {static_cast<std::uint64_t>(s)});
  };
  c.median_epochs = bootstrap_quantile(epochs, kMedian, stream(BootStat::MedianEpochs));
  c.p90_epochs = bootstrap_quantile(epochs, kP90, stream(BootStat::P90Epochs));
  c.median_seconds = bootstrap_quantile(seconds, kMedian, stream(BootStat::MedianSeconds));
  c.p90_seconds = bootstrap_quantile(std::move(seconds), kP90, stream(BootStat::P90Seconds));
  return c;
}

CellComparison compare_cells(const CellStats& reference, const CellStats& algo, int cap) {
  CellComparison out;
  const double c = cap;
  out.ratio = median_ratio(reference.median_epochs.value, algo.median_epochs.value, c);
  out.fisher_p =
      fisher_exact_two_sided(algo.successes, algo.trials, reference.successes, reference.trials);
  std::vector<Bounded> reps;
  const auto& a = reference.median_epochs.replicates;
  const auto& b = algo.median_epochs.replicates;
  // The replicates are stored sorted; pairing them in a fixed random order keeps the two
  // cells' resamples independent (as resampling each cell separately does).
  std::vector<std::size_t> order(b.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  Rng shuffle(derive_seed(kBootstrapDomain, {b.size()}));
  for (std::size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[shuffle.next_u64() % i]);
  }
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (auto r = median_ratio(a[i], b[order[i]], c)) reps.push_back(*r);
  }
  if (reps.empty()) return out;
  std::stable_sort(reps.begin(), reps.end(),
                   [](const Bounded& x, const Bounded& y) { return x.value < y.value; });
  const double last = static_cast<double>(reps.size() - 1);
  out.ratio_lo = reps[static_cast<std::size_t>(std::floor(kIntervalTail * last))];
  out.ratio_hi = reps[static_cast<std::size_t>(std::ceil((1.0 - kIntervalTail) * last))];
  return out;
}

// On finite values the same arithmetic, lo + frac (hi - lo), as before failures counted.
double quantile(std::vector<double> values, double p) {
  return quantile_with_failures(std::move(values), p);
}

CellSummary summarize(const std::vector<TrialRecord>& records) {
  CellSummary s;
  s.trials = static_cast<int>(records.size());
  std::vector<double> epochs;
  for (const auto& o : records) {
    if (o.success() && o.epochs_to_success) epochs.push_back(*o.epochs_to_success);
    if (o.diverged()) ++s.diverged;
  }
  s.successes = static_cast<int>(epochs.size());
  if (s.trials > 0) s.success_rate = static_cast<double>(s.successes) / s.trials;
  if (!epochs.empty()) {
    s.mean_epochs =
        std::accumulate(epochs.begin(), epochs.end(), 0.0) / static_cast<double>(epochs.size());
    s.median_epochs = quantile(epochs, kMedian);
    s.p10_epochs = quantile(epochs, kP10);
    s.p90_epochs = quantile(epochs, kP90);
  }
  return s;
}

std::vector<CellSummary> summarize_cells(const SweepPlan& plan, const SweepResults& results) {
  std::vector<CellSummary> cells;
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      std::vector<TrialRecord> done;
      for (int t = 0; t < plan.trials; ++t) {
        const auto& r = results.at(plan.task_index(a, d, t));
        if (r) done.push_back(*r);
      }
      cells.push_back(summarize(done));
    }
  }
  return cells;
}

}  // namespace cac::tasks
