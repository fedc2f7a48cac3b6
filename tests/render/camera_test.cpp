// The follow camera: eases towards the cart, never lets it stray past the clamp, and its
// path does not depend on the frame rate beyond the discretisation.
#include "cac/render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cac::render {
namespace {

TEST(CameraFollow, StartsAtStartAndConverges) {
  CameraFollow cam(1.0);
  EXPECT_EQ(cam.x(), 1.0);
  for (int k = 0; k < 500; ++k) cam.update(2.0, 0.02);  // 10 s >> 0.6 s time constant
  EXPECT_NEAR(cam.x(), 2.0, 1e-6);
}

TEST(CameraFollow, FirstOrderResponse) {
  CameraFollowParams p;
  p.max_offset_m = 100.0;
  CameraFollow cam(0.0, p);
  cam.update(1.0, p.time_constant_s);  // one time constant: 1 - 1/e of the way
  EXPECT_NEAR(cam.x(), 1.0 - std::exp(-1.0), 1e-12);
}

TEST(CameraFollow, FrameRateIndependent) {
  CameraFollow a(0.0), b(0.0);
  for (int k = 0; k < 25; ++k) a.update(1.5, 0.04);
  for (int k = 0; k < 100; ++k) b.update(1.5, 0.01);
  EXPECT_NEAR(a.x(), b.x(), 1e-12);
}

TEST(CameraFollow, ClampKeepsCartInView) {
  CameraFollowParams p;
  p.max_offset_m = 0.5;
  CameraFollow cam(0.0, p);
  EXPECT_NEAR(cam.update(3.0, 0.02), 2.5, 1e-12);  // jumped cart: camera pulled along
  EXPECT_NEAR(cam.update(-3.0, 0.02), -2.5, 1e-12);
}

TEST(CameraFollow, ZeroDtDoesNotMove) {
  CameraFollow cam(0.0);
  EXPECT_EQ(cam.update(1.0, 0.0), 0.0);
}

}  // namespace
}  // namespace cac::render
