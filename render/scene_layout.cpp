// The bodies of the cart-pole scene and where one frame puts them (scene_layout.h).
#include "cac/render/scene_layout.h"

#include <algorithm>
#include <numbers>

namespace cac::render {

namespace {

using m3d::Mat4;
using m3d::Vec3;

// Body dimensions [m]: a cart of plausible proportions for a 1 m pole.
constexpr float kRailHeight = 0.04F;
constexpr float kRailDepth = 0.10F;
constexpr float kRailOverhang = 0.6F;  // rail beyond each failure mark
constexpr float kWheelRadius = 0.055F;
constexpr float kWheelThickness = 0.035F;
constexpr float kWheelInset = 0.16F;  // wheel centre from cart centre along x
constexpr float kCartWidth = 0.5F;
constexpr float kCartHeight = 0.2F;
constexpr float kCartDepth = 0.26F;
constexpr float kCartBottom = kRailHeight + kWheelRadius * 0.9F;
constexpr float kPivotHeight = kCartBottom + kCartHeight;
// The pole swings in front of the cart (towards the camera) so the cart never hides it.
constexpr float kPoleZ = kCartDepth / 2 + 0.05F;
constexpr float kPoleRadius = 0.022F;
constexpr float kAxleRadius = 0.018F;
constexpr float kMarkPostHeight = 0.55F;
constexpr float kMarkPostWidth = 0.05F;
constexpr float kMarkPostZ = -0.3F;  // behind the rail so the cart passes in front
constexpr float kMarkLineWidth = 0.035F;
constexpr float kMarkLineDepth = 0.3F;  // a tick across the rail, not a line into the distance

// Colours (sRGB). The pole's orange and the cart's blue differ in hue from everything else
// so the tests can find them by colour.
constexpr Vec3 kCartColor{0.16F, 0.36F, 0.78F};
constexpr Vec3 kPoleColor{0.96F, 0.62F, 0.12F};
constexpr Vec3 kWheelColor{0.12F, 0.12F, 0.13F};
constexpr Vec3 kRailColor{0.55F, 0.56F, 0.58F};
constexpr Vec3 kMarkColor{0.85F, 0.1F, 0.1F};
constexpr Vec3 kCentreColor{0.95F, 0.95F, 0.95F};
constexpr float kMetalSpecular = 0.5F;
constexpr float kPaintSpecular = 0.25F;

// A box from its centre and size.
Mat4 box(Vec3 centre, Vec3 size) { return m3d::translate(centre) * m3d::scale(size); }

}  // namespace

Mesh upload(const std::vector<Vertex>& vertices) {
  Mesh m;
  if (!vertices.empty()) {
    m.lo = m.hi = {vertices[0].px, vertices[0].py, vertices[0].pz};
    for (const Vertex& v : vertices) {
      m.lo = {std::min(m.lo.x, v.px), std::min(m.lo.y, v.py), std::min(m.lo.z, v.pz)};
      m.hi = {std::max(m.hi.x, v.px), std::max(m.hi.y, v.py), std::max(m.hi.z, v.pz)};
    }
  }
  m.vao = gl::make_vertex_array();
  m.vbo = gl::make_buffer();
  m.count = static_cast<GLsizei>(vertices.size());
  glBindVertexArray(m.vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        // GL takes a buffer offset as a pointer.
                        reinterpret_cast<const void*>(3 * sizeof(float)));  // NOLINT
  glBindVertexArray(0);
  return m;
}

std::vector<Draw> layout_scene(const FrameInfo& frame, const SceneContext& scene_ctx,
                               double pole_half_length, const Mesh& cube, const Mesh& cylinder) {
  std::vector<Draw> d;
  const auto origin = static_cast<float>(scene_ctx.track_origin);
  const auto limit = static_cast<float>(scene_ctx.track_limit);
  const float rail_half = limit + kRailOverhang;
  d.push_back({&cube, box({origin, kRailHeight / 2, 0}, {2 * rail_half, kRailHeight, kRailDepth}),
               kRailColor, kMetalSpecular, false});
  for (const float side : {-1.0F, 1.0F}) {
    const float mx = origin + side * limit;
    d.push_back({&cube,
                 box({mx, kMarkPostHeight / 2, kMarkPostZ},
                     {kMarkPostWidth, kMarkPostHeight, kMarkPostWidth}),
                 kMarkColor, kPaintSpecular, true});
    d.push_back(
        {&cube,
         box({mx, kRailHeight + kShadowLift, 0}, {kMarkLineWidth, 2 * kShadowLift, kMarkLineDepth}),
         kMarkColor, kPaintSpecular, false});
  }
  d.push_back({&cube,
               box({origin, kRailHeight + kShadowLift, 0},
                   {kMarkLineWidth / 2, 2 * kShadowLift, kMarkLineDepth / 2}),
               kCentreColor, kPaintSpecular, false});

  const auto x = static_cast<float>(frame.state.x);
  d.push_back({&cube,
               box({x, kCartBottom + kCartHeight / 2, 0}, {kCartWidth, kCartHeight, kCartDepth}),
               kCartColor, kPaintSpecular, true});
  const Mat4 wheel_axis = m3d::rotate_x(std::numbers::pi_v<float> / 2);  // +y -> +z
  for (const float sx : {-1.0F, 1.0F}) {
    for (const float sz : {-1.0F, 1.0F}) {
      const float z_start = sz > 0 ? kCartDepth / 2 : -kCartDepth / 2 - kWheelThickness;
      d.push_back({&cylinder,
                   m3d::translate({x + sx * kWheelInset, kRailHeight + kWheelRadius, z_start}) *
                       wheel_axis * m3d::scale({kWheelRadius, kWheelThickness, kWheelRadius}),
                   kWheelColor, kMetalSpecular, true});
    }
  }
  d.push_back({&cylinder,
               m3d::translate({x, kPivotHeight - kAxleRadius, kCartDepth / 2}) * wheel_axis *
                   m3d::scale({kAxleRadius, kPoleZ - kCartDepth / 2 + kPoleRadius, kAxleRadius}),
               kWheelColor, kMetalSpecular, false});
  const auto pole_length = static_cast<float>(2.0 * pole_half_length);
  // rotate_z(-theta) turns +y towards +x for theta > 0: the tip leans towards +x.
  d.push_back({&cylinder,
               m3d::translate({x, kPivotHeight - kAxleRadius, kPoleZ}) *
                   m3d::rotate_z(static_cast<float>(-frame.state.theta)) *
                   m3d::scale({kPoleRadius, pole_length, kPoleRadius}),
               kPoleColor, kPaintSpecular, true});
  return d;
}

}  // namespace cac::render
