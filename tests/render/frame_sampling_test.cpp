// Resampling to the frame clock: exact picks when dt divides the frame period, linear
// interpolation otherwise, zero-order hold of the action, and the frame count at the end.
#include "cac/render/frame_sampling.h"

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::render {
namespace {

std::vector<FrameInfo> ramp(double dt, int steps) {
  std::vector<FrameInfo> s;
  for (int k = 0; k <= steps; ++k) {
    FrameInfo f;
    f.t = k * dt;
    f.state = {2.0 * f.t, 2.0, -f.t, -1.0};
    f.value = 10.0 * f.t;
    f.action = k;  // step index: shows which sample's action is held
    s.push_back(f);
  }
  return s;
}

TEST(FrameSampling, TenSecondsAtFiftyFpsGiveFiveHundredOneFrames) {
  // 0 .. 10 s inclusive, whatever dt; 0.02 is not exact in binary, the end tolerance copes.
  EXPECT_EQ(resample_to_fps(ramp(0.01, 1000), 50.0).size(), 501U);
  EXPECT_EQ(resample_to_fps(ramp(0.02, 500), 50.0).size(), 501U);
  EXPECT_EQ(resample_to_fps(ramp(0.0025, 4000), 50.0).size(), 501U);
}

TEST(FrameSampling, PicksSamplesWhenDtDividesTheFramePeriod) {
  const auto frames = resample_to_fps(ramp(0.01, 100), 50.0);
  ASSERT_EQ(frames.size(), 51U);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_NEAR(frames[k].t, 0.02 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(frames[k].state.x, 0.04 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(frames[k].action, 2.0 * static_cast<double>(k), 1e-9);
  }
}

TEST(FrameSampling, InterpolatesStateAndHoldsAction) {
  // dt = 0.03 against frames every 0.02 s: frame 1 (t = 0.02) lies 2/3 into step 0.
  const auto frames = resample_to_fps(ramp(0.03, 20), 50.0);
  EXPECT_NEAR(frames[1].state.x, 0.04, 1e-12);
  EXPECT_NEAR(frames[1].state.theta, -0.02, 1e-12);
  EXPECT_NEAR(frames[1].value, 0.2, 1e-12);
  EXPECT_EQ(frames[1].action, 0.0);  // the action of step 0, applied until t = 0.03
  EXPECT_EQ(frames[2].action, 1.0);  // t = 0.04 lies in step 1
}

TEST(FrameSampling, SecondsCapsTheLength) {
  EXPECT_EQ(resample_to_fps(ramp(0.01, 1000), 50.0, 2.0).size(), 101U);
  EXPECT_EQ(resample_to_fps(ramp(0.01, 100), 50.0, 5.0).size(), 51U);  // shorter trajectory
}

TEST(FrameSampling, SingleSampleGivesOneFrame) {
  const auto frames = resample_to_fps(ramp(0.01, 0), 50.0);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].state.x, 0.0);
}

TEST(FrameSampling, UnknownValueStaysUnknown) {
  auto s = ramp(0.03, 3);
  for (auto& f : s) f.value = std::numeric_limits<double>::quiet_NaN();
  const auto frames = resample_to_fps(s, 50.0);
  // Frames at 0, 0.02, ..., 0.08 s, some between samples (interpolated): none may invent a V.
  ASSERT_EQ(frames.size(), 5U);
  for (const auto& f : frames) EXPECT_FALSE(f.has_value()) << f.t;
}

TEST(FrameSampling, RejectsBadInput) {
  EXPECT_THROW(resample_to_fps(ramp(0.01, 10), 0.0), UsageError);
  EXPECT_THROW(resample_to_fps(ramp(0.01, 10), -5.0), UsageError);
  EXPECT_THROW(resample_to_fps({}, 50.0), UsageError);
  auto s = ramp(0.01, 10);
  s[5].t = s[4].t;
  EXPECT_THROW(resample_to_fps(s, 50.0), UsageError);
}

}  // namespace
}  // namespace cac::render
