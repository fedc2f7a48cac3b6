// The cart-pole's bodies as drawn (render/renderer.cpp draws them): their sizes and colours,
// the GL meshes they use, and one frame's list of draws. Only the pole length comes from the
// physics.
#pragma once

#include <vector>

#include "cac/render/gl.h"
#include "cac/render/gl_context.h"
#include "cac/render/math3d.h"
#include "cac/render/meshes.h"
#include "cac/render/renderer.h"

namespace cac::render {

inline constexpr float kGroundHalfSize = 200.0F;  // [m]
inline constexpr float kShadowLift = 0.002F;      // [m] above the ground, against z-fighting

struct Mesh {
  gl::VertexArray vao;
  gl::Buffer vbo;
  GLsizei count = 0;
  m3d::Vec3 lo{}, hi{};  // bounding box of the vertices [model units]
};

// Uploads vertices into a new mesh (the current GL context's).
Mesh upload(const std::vector<Vertex>& vertices);

struct Draw {
  const Mesh* mesh = nullptr;
  m3d::Mat4 model;
  m3d::Vec3 color;
  float specular = 0.0F;
  bool casts_shadow = false;
};

// The rail, failure marks, cart, wheels, axle and pole of one frame, drawn with `cube` and
// `cylinder`.
std::vector<Draw> layout_scene(const FrameInfo& frame, const SceneContext& scene_ctx,
                               double pole_half_length, const Mesh& cube, const Mesh& cylinder);

}  // namespace cac::render
