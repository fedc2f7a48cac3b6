// Tests of the normalized Gaussian grid code: unit count and layout, partition of unity, the
// product form equal to the normalized network computed unit by unit, circular axes, far
// extrapolation to the nearest unit, and bad axes or inputs.
#include "cac/core/rbf_code.h"

#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::core {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A line axis with 3 centres, a circular axis with 4 and a line axis with 2.
RbfCode small_code() {
  return RbfCode({{"a", {-1.0, 0.0, 1.0}, 0.5, 0.0},
                  {"angle", {0.0, kTwoPi / 4, kTwoPi / 2, 3 * kTwoPi / 4}, 0.8, kTwoPi},
                  {"b", {-2.0, 2.0}, 1.5, 0.0}});
}

std::vector<double> code_of(const RbfCode& c, std::array<double, 3> v) {
  std::vector<double> out(static_cast<std::size_t>(c.units()));
  c.encode(v, out);
  return out;
}

TEST(RbfCode, UnitsAreTheProductOfCentreCounts) { EXPECT_EQ(small_code().units(), 24); }

TEST(RbfCode, CodeIsAPartitionOfUnity) {
  const RbfCode c = small_code();
  for (const auto& v : {std::array{0.3, 1.0, -0.7}, std::array{-5.0, -9.0, 40.0}}) {
    const auto out = code_of(c, v);
    EXPECT_NEAR(std::accumulate(out.begin(), out.end(), 0.0), 1.0, 1e-14);
    for (double o : out) EXPECT_GE(o, 0.0);
  }
}

// The product of per-axis normalized activations is the normalized Gaussian network over
// the product units, g_u(v) / sum_w g_w(v), with g_u = exp(-sum_d d_d^2 / (2 w_d^2)).
TEST(RbfCode, ProductEqualsTheNormalizedNetworkUnitByUnit) {
  const RbfCode c = small_code();
  const std::array v{0.3, 2.0, -0.7};
  const auto out = code_of(c, v);
  std::vector<double> brute;
  const auto& ax = c.axes();
  for (double cb : ax[2].centers) {
    for (double ca : ax[1].centers) {
      for (double c0 : ax[0].centers) {
        const double d0 = v[0] - c0;
        const double d1 = std::remainder(v[1] - ca, kTwoPi);
        const double d2 = v[2] - cb;
        brute.push_back(std::exp(-d0 * d0 / (2 * ax[0].width * ax[0].width) -
                                 d1 * d1 / (2 * ax[1].width * ax[1].width) -
                                 d2 * d2 / (2 * ax[2].width * ax[2].width)));
      }
    }
  }
  const double sum = std::accumulate(brute.begin(), brute.end(), 0.0);
  ASSERT_EQ(out.size(), brute.size());
  for (std::size_t u = 0; u < out.size(); ++u) EXPECT_NEAR(out[u], brute[u] / sum, 1e-14) << u;
}

TEST(RbfCode, CircularAxisIsPeriodic) {
  const RbfCode c = small_code();
  const auto a = code_of(c, {0.2, 0.4, 1.0});
  const auto b = code_of(c, {0.2, 0.4 + 3 * kTwoPi, 1.0});
  const auto m = code_of(c, {0.2, 0.4 - kTwoPi, 1.0});
  for (std::size_t u = 0; u < a.size(); ++u) {
    EXPECT_NEAR(a[u], b[u], 1e-12);
    EXPECT_NEAR(a[u], m[u], 1e-12);
  }
}

TEST(RbfCode, FarOutsideTheGridTheNearestUnitTakesAll) {
  const RbfCode c({{"a", {-1.0, 0.0, 1.0}, 0.1, 0.0}});
  std::array<double, 3> out{};
  c.encode(std::array{1e6}, out);  // every plain Gaussian underflows to 0 here
  EXPECT_DOUBLE_EQ(out[2], 1.0);
  EXPECT_DOUBLE_EQ(out[0] + out[1], 0.0);
}

TEST(RbfCode, RefusesBadAxesAndInputs) {
  EXPECT_THROW(RbfCode({}), UsageError);
  EXPECT_THROW(RbfCode({{"a", {}, 1.0, 0.0}}), UsageError);
  EXPECT_THROW(RbfCode({{"a", {0.0}, 0.0, 0.0}}), UsageError);
  EXPECT_THROW(RbfCode({{"a", {std::nan("")}, 1.0, 0.0}}), UsageError);
  EXPECT_THROW(RbfCode({{"a", {0.0}, 1.0, -1.0}}), UsageError);
  const RbfCode c = small_code();
  std::vector<double> out(24);
  EXPECT_THROW(c.encode(std::array{0.0, 0.0}, out), std::invalid_argument);
  EXPECT_THROW(c.encode(std::array{0.0, std::nan(""), 0.0}, out), std::invalid_argument);
  std::vector<double> short_out(3);
  EXPECT_THROW(c.encode(std::array{0.0, 0.0, 0.0}, short_out), std::invalid_argument);
}

}  // namespace
}  // namespace cac::core
