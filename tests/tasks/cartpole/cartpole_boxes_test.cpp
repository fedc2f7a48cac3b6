// Tests of the 1983 box observation: 162 boxes, the exact edges of the paper in their box
// numbering (x fastest), the failure limits as outer edges, and the widened 36 deg variant.
#include "cac/tasks/cartpole/cartpole_boxes.h"

#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace cac::tasks {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

int box(const core::BoxCode& c, double x, double xd, double th_deg, double thd_deg) {
  const auto b = c.box(std::array{x, xd, th_deg * kDeg, thd_deg * kDeg});
  return b ? *b : -1;
}

TEST(CartPoleBoxes, HasThe162BoxesOf1983) {
  EXPECT_EQ(cartpole_box_code(2.4, 12.0).boxes(), kCartPoleBoxes);
  EXPECT_EQ(cartpole_box_code(2.4, 36.0).boxes(), kCartPoleBoxes);
}

TEST(CartPoleBoxes, EdgesAreExact) {
  const core::BoxCode c = cartpole_box_code(2.4, 12.0);
  // x: [-2.4, -0.8) [-0.8, 0.8) [0.8, 2.4]
  EXPECT_EQ(box(c, -2.4, -1, -7, -60), 0);
  EXPECT_EQ(box(c, std::nextafter(-0.8, -1.0), -1, -7, -60), 0);
  EXPECT_EQ(box(c, -0.8, -1, -7, -60), 1);
  EXPECT_EQ(box(c, 0.8, -1, -7, -60), 2);
  EXPECT_EQ(box(c, 2.4, -1, -7, -60), 2);
  // x_dot at +-0.5 m/s: stride 3
  EXPECT_EQ(box(c, -1, -0.5, -7, -60), 3);
  EXPECT_EQ(box(c, -1, 0.5, -7, -60), 6);
  // theta at -6, -1, 0, 1, 6 deg: stride 9 (the edges in radians, as the code holds them)
  const auto th = [&](double rad) {
    const auto b = c.box(std::array{-1.0, -1.0, rad, -60 * kDeg});
    return b ? *b : -1;
  };
  EXPECT_EQ(th(std::nextafter(-6 * kDeg, -1.0)), 0);
  EXPECT_EQ(th(-6 * kDeg), 9);
  EXPECT_EQ(th(-1 * kDeg), 18);
  EXPECT_EQ(th(-1e-12), 18);
  EXPECT_EQ(th(0.0), 27);
  EXPECT_EQ(th(1 * kDeg), 36);
  EXPECT_EQ(th(6 * kDeg), 45);
  // theta_dot at +-50 deg/s: stride 54
  EXPECT_EQ(box(c, -1, -1, -7, -50), 54);
  EXPECT_EQ(box(c, -1, -1, -7, 50), 108);
  EXPECT_EQ(box(c, 2.4, 1, 11, 1000), 161);  // the last box
}

TEST(CartPoleBoxes, BeyondTheFailureLimitsIsNoBox) {
  const core::BoxCode c = cartpole_box_code(2.4, 12.0);
  EXPECT_EQ(box(c, 2.41, 0, 0, 0), -1);
  EXPECT_EQ(box(c, -2.41, 0, 0, 0), -1);
  EXPECT_EQ(box(c, 0, 0, 12.01, 0), -1);
  EXPECT_EQ(box(c, 0, 0, -12.01, 0), -1);
  EXPECT_NE(box(c, 0, 1e6, 0, -1e6), -1);  // the velocities are open-ended
}

TEST(CartPoleBoxes, The36DegreeLimitWidensTheOuterThetaBoxes) {
  const core::BoxCode c = cartpole_box_code(2.4, 36.0);
  EXPECT_EQ(box(c, -1, -1, 30, -60), 45);
  EXPECT_EQ(box(c, -1, -1, -30, -60), 0);
  EXPECT_EQ(box(c, -1, -1, 36.01, -60), -1);
}

}  // namespace
}  // namespace cac::tasks
