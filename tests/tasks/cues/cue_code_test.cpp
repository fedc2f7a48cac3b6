// Closed-form properties of the microstimulus code: peak positions at trace heights i/m,
// the trace-height scaling, and temporal precision falling with elapsed time.
#include "cac/tasks/cues/cue_code.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::tasks {
namespace {

std::vector<double> at_age(const MicrostimulusCode& c, int age) {
  std::vector<double> x(static_cast<std::size_t>(c.count));
  c.features(age, x);
  return x;
}

TEST(microstimulus, AtOnsetEqualsTheGaussianOfTraceHeightOne) {
  const MicrostimulusCode c;
  const std::vector<double> x = at_age(c, 0);
  for (int i = 1; i <= c.count; ++i) {
    const double d = 1.0 - static_cast<double>(i) / c.count;
    const double expect = std::exp(-d * d / (2 * c.width * c.width));
    EXPECT_NEAR(x[static_cast<std::size_t>(i - 1)], expect, 1e-12 * expect);  // rounding only
  }
  EXPECT_DOUBLE_EQ(x.back(), 1.0);  // the last microstimulus is centred on y = 1
}

TEST(microstimulus, NeverStartedIsSilent) {
  const MicrostimulusCode c;
  for (double v : at_age(c, -1)) EXPECT_EQ(v, 0.0);
}

// Over a fine grid of trace heights (decay close to 1), x_i(y) = y exp(-(y-i/m)^2/2s^2) peaks
// where its derivative vanishes: y^2 - (i/m) y - s^2 = 0, y* = (i/m + sqrt((i/m)^2 + 4 s^2))/2,
// which tends to i/m for s << i/m.
TEST(microstimulus, EachFeaturePeaksAtItsTraceHeight) {
  MicrostimulusCode c;
  c.decay = 0.9999;  // y moves by ~1e-4 per step: the peak age is resolved finely
  const int ages = 40000;
  std::vector<int> best(static_cast<std::size_t>(c.count), 0);
  std::vector<double> best_v(static_cast<std::size_t>(c.count), -1.0);
  for (int a = 0; a < ages; ++a) {
    const std::vector<double> x = at_age(c, a);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i] > best_v[i]) {
        best_v[i] = x[i];
        best[i] = a;
      }
    }
  }
  for (int i = 10; i < c.count; ++i) {  // peaks at y >= 0.22, inside the grid (y >= 0.018)
    const double mu = static_cast<double>(i) / c.count;
    const double y_star = (mu + std::sqrt(mu * mu + 4 * c.width * c.width)) / 2;
    const double y_peak = std::pow(c.decay, best[static_cast<std::size_t>(i - 1)]);
    EXPECT_NEAR(y_peak, y_star, 2e-4) << "microstimulus " << i;
  }
}

// Half-height width in steps of microstimulus i. In trace height every width is about the same
// 2 sigma sqrt(2 ln 2); y falls by a factor `decay` per step, so near y = i/m a height interval dy
// spans dy / (y |ln decay|) steps: the later the peak, the wider it is in time (~ 1/y).
int half_height_steps(const MicrostimulusCode& c, int i) {
  constexpr int kAges = 400;
  std::vector<double> xi;
  for (int a = 0; a < kAges; ++a) xi.push_back(at_age(c, a)[static_cast<std::size_t>(i - 1)]);
  const double peak = *std::max_element(xi.begin(), xi.end());
  return static_cast<int>(
      std::count_if(xi.begin(), xi.end(), [&](double v) { return v >= peak / 2; }));
}

TEST(microstimulus, TemporalPrecisionFallsWithElapsedTime) {
  const MicrostimulusCode c;
  // Interior microstimuli (peaks well inside (0, 1), so both flanks are in the record).
  constexpr int kFirst = 40;
  constexpr int kLast = 20;
  for (int i = kFirst; i > kLast; --i) {
    EXPECT_GE(half_height_steps(c, i - 1), half_height_steps(c, i)) << "microstimulus " << i;
  }
  // Peaks at y = 0.4 vs 0.8: about twice as wide in time.
  EXPECT_GT(half_height_steps(c, kLast), 1.5 * half_height_steps(c, kFirst));
}

TEST(microstimulus, ValidateNamesTheField) {
  MicrostimulusCode c;
  c.decay = 1.0;
  try {
    c.validate("task.microstimulus.");
    ADD_FAILURE();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("task.microstimulus.decay"), std::string::npos);
  }
  c = MicrostimulusCode{};
  c.count = 0;
  EXPECT_THROW(c.validate(""), UsageError);
}

}  // namespace
}  // namespace cac::tasks
