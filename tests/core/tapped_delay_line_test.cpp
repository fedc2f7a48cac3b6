// Tests of the complete-serial-compound code: one active tap per line, walking and falling off.
#include "cac/core/tapped_delay_line.h"

#include <array>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::core {
namespace {

TEST(TappedDelayLine, OnsetWalksDownTheLineAndFallsOff) {
  TappedDelayLine csc(2, 3);
  ASSERT_EQ(csc.size(), 6);
  const std::array<bool, 2> none{false, false};
  const std::array<bool, 2> first{true, false};
  const std::array<bool, 2> second{false, true};
  EXPECT_EQ(csc.step(none).sum(), 0.0);
  Eigen::VectorXd phi = csc.step(first);
  EXPECT_EQ(phi[0], 1.0);
  EXPECT_EQ(phi.sum(), 1.0);
  phi = csc.step(second);
  EXPECT_EQ(phi[1], 1.0);
  EXPECT_EQ(phi[3], 1.0);
  EXPECT_EQ(phi.sum(), 2.0);
  phi = csc.step(none);
  EXPECT_EQ(phi[2], 1.0);
  EXPECT_EQ(phi[4], 1.0);
  phi = csc.step(none);  // line 0 has fallen off its 3 taps
  EXPECT_EQ(phi[5], 1.0);
  EXPECT_EQ(phi.sum(), 1.0);
  EXPECT_EQ(csc.step(none).sum(), 0.0);
  EXPECT_EQ(csc.step(first)[0], 1.0);  // a new onset restarts the line
}

TEST(TappedDelayLine, RefusesEmptyShapesAndWrongOnsetCounts) {
  EXPECT_THROW(TappedDelayLine(0, 3), UsageError);
  EXPECT_THROW(TappedDelayLine(1, 0), UsageError);
  TappedDelayLine csc(2, 3);
  const std::array<bool, 1> one{true};
  EXPECT_THROW(csc.step(one), RuntimeFailure);
}

}  // namespace
}  // namespace cac::core
