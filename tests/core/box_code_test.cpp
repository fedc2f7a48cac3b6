// Tests of the box code: box count, mixed-radix numbering, exact edges (closed below, the last
// interval closed above), out-of-range and NaN inputs, one-hot encoding and bad axes.
#include "cac/core/box_code.h"

#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two axes: a in [0, 1) [1, 2], b open-ended with one cut at 0.
BoxCode small_code() { return BoxCode({{"a", {0.0, 1.0, 2.0}}, {"b", {-kInf, 0.0, kInf}}}); }

TEST(BoxCode, CountIsTheProductOfIntervals) {
  EXPECT_EQ(small_code().boxes(), 4);
  // The 1983 layout: 3 x 3 x 6 x 3 = 162.
  const BoxCode bsa({{"x", {-2.4, -0.8, 0.8, 2.4}},
                     {"x_dot", {-kInf, -0.5, 0.5, kInf}},
                     {"theta", {-12, -6, -1, 0, 1, 6, 12}},
                     {"theta_dot", {-kInf, -50, 50, kInf}}});
  EXPECT_EQ(bsa.boxes(), 162);
}

TEST(BoxCode, FirstAxisVariesFastest) {
  const BoxCode c = small_code();
  EXPECT_EQ(c.box(std::array{0.5, -1.0}), 0);
  EXPECT_EQ(c.box(std::array{1.5, -1.0}), 1);
  EXPECT_EQ(c.box(std::array{0.5, 1.0}), 2);
  EXPECT_EQ(c.box(std::array{1.5, 1.0}), 3);
}

TEST(BoxCode, EdgesBelongToTheIntervalAboveAndTheTopEdgeToTheLast) {
  const BoxCode c = small_code();
  EXPECT_EQ(c.box(std::array{0.0, 0.0}), 2);      // a = 0 in [0,1), b = 0 in [0,inf)
  EXPECT_EQ(c.box(std::array{1.0, -1e-300}), 1);  // a = 1 opens [1, 2]
  EXPECT_EQ(c.box(std::array{std::nextafter(1.0, 0.0), -1.0}), 0);  // just below the cut
  EXPECT_EQ(c.box(std::array{2.0, -1.0}), 1);                       // top edge is inside
}

TEST(BoxCode, OutOfRangeAndNanFallInNoBox) {
  const BoxCode c = small_code();
  EXPECT_FALSE(c.box(std::array{-1e-12, 0.0}).has_value());
  EXPECT_FALSE(c.box(std::array{std::nextafter(2.0, 3.0), 0.0}).has_value());
  EXPECT_FALSE(c.box(std::array{0.5, std::nan("")}).has_value());
  EXPECT_EQ(c.box(std::array{0.5, 1e300}), 2);  // open-ended axis: never out of range
  std::vector<double> out(4, 7.0);
  c.encode(std::array{5.0, 0.0}, out);
  for (double v : out) EXPECT_EQ(v, 0.0);
}

TEST(BoxCode, EncodeIsOneHotAndEveryBoxIsReachable) {
  const BoxCode c = small_code();
  std::set<int> seen;
  for (double a : {0.2, 1.2}) {
    for (double b : {-3.0, 3.0}) {
      std::vector<double> out(4);
      c.encode(std::array{a, b}, out);
      int ones = 0;
      for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] == 1.0) {
          ++ones;
          seen.insert(static_cast<int>(i));
        } else {
          EXPECT_EQ(out[i], 0.0);
        }
      }
      EXPECT_EQ(ones, 1);
    }
  }
  EXPECT_EQ(seen.size(), 4U);
}

TEST(BoxCode, RejectsBadAxesAndSizes) {
  EXPECT_THROW(BoxCode({}), UsageError);
  EXPECT_THROW(BoxCode({{"a", {1.0}}}), UsageError);
  EXPECT_THROW(BoxCode({{"a", {0.0, 0.0}}}), UsageError);
  EXPECT_THROW(BoxCode({{"a", {1.0, 0.0}}}), UsageError);
  EXPECT_THROW(BoxCode({{"a", {0.0, std::nan("")}}}), UsageError);
  const BoxCode c = small_code();
  EXPECT_THROW((void)c.box(std::array{0.5}), std::invalid_argument);
  std::vector<double> out(3);
  EXPECT_THROW(c.encode(std::array{0.5, 0.5}, out), std::invalid_argument);
}

}  // namespace
}  // namespace cac::core
