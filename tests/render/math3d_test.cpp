// Tests of render/math3d.h: the planar shadow projection.
#include "cac/render/math3d.h"

#include <gtest/gtest.h>

namespace cac::render::m3d {
namespace {

Vec3 apply(const Mat4& m, Vec3 p) {
  const float in[4] = {p.x, p.y, p.z, 1.0F};
  float out[4] = {};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out[r] += m.at(r, c) * in[c];
  }
  return {out[0] / out[3], out[1] / out[3], out[2] / out[3]};
}

TEST(Math3d, PlanarShadowLandsOnThePlaneAlongTheLight) {
  const Vec3 light = normalize({-0.35F, 1.0F, 0.55F});
  constexpr float kPlane = 0.002F;
  const Mat4 s = planar_shadow(light, kPlane);
  for (const Vec3 p : {Vec3{0.0F, 1.0F, 0.0F}, Vec3{1.5F, 0.3F, -0.2F}, Vec3{-2.0F, 2.0F, 0.4F}}) {
    const Vec3 q = apply(s, p);
    EXPECT_NEAR(q.y, kPlane, 1e-6F);
    // p - q is parallel to the light: their cross product vanishes.
    const Vec3 c = cross(p - q, light);
    EXPECT_NEAR(dot(c, c), 0.0F, 1e-10F);
  }
  // A point already on the plane is its own shadow.
  const Vec3 on{0.7F, kPlane, -0.1F};
  const Vec3 q = apply(s, on);
  EXPECT_NEAR(q.x, on.x, 1e-6F);
  EXPECT_NEAR(q.z, on.z, 1e-6F);
}

}  // namespace
}  // namespace cac::render::m3d
