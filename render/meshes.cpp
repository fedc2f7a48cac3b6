// CPU-side triangle lists of the cube, cylinder and ground meshes (render/meshes.h).
#include "cac/render/meshes.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "cac/render/math3d.h"

namespace cac::render {

namespace {

using m3d::Vec3;

// Two triangles a-b-c and a-c-d, counter-clockwise seen from the side `n` points to.
void add_quad(std::vector<Vertex>& v, Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 n) {
  for (const Vec3& p : {a, b, c, a, c, d}) v.push_back({p.x, p.y, p.z, n.x, n.y, n.z});
}

}  // namespace

std::vector<Vertex> cube_vertices() {
  std::vector<Vertex> v;
  const float h = 0.5F;
  add_quad(v, {h, -h, -h}, {h, h, -h}, {h, h, h}, {h, -h, h}, {1, 0, 0});
  add_quad(v, {-h, -h, h}, {-h, h, h}, {-h, h, -h}, {-h, -h, -h}, {-1, 0, 0});
  add_quad(v, {-h, h, -h}, {-h, h, h}, {h, h, h}, {h, h, -h}, {0, 1, 0});
  add_quad(v, {-h, -h, h}, {-h, -h, -h}, {h, -h, -h}, {h, -h, h}, {0, -1, 0});
  add_quad(v, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}, {0, 0, 1});
  add_quad(v, {h, -h, -h}, {-h, -h, -h}, {-h, h, -h}, {h, h, -h}, {0, 0, -1});
  return v;
}

std::vector<Vertex> cylinder_vertices() {
  constexpr int kSegments = 24;
  std::vector<Vertex> v;
  for (int i = 0; i < kSegments; ++i) {
    const float a0 = 2.0F * std::numbers::pi_v<float> * i / kSegments;
    const float a1 = 2.0F * std::numbers::pi_v<float> * (i + 1) / kSegments;
    const Vec3 p0{std::cos(a0), 0, std::sin(a0)};
    const Vec3 p1{std::cos(a1), 0, std::sin(a1)};
    const Vec3 up{0, 1, 0};
    // Side: per-vertex normals for smooth shading.
    for (const auto& [p, n] : {std::pair{p0, p0}, std::pair{p0 + up, p0}, std::pair{p1 + up, p1},
                               std::pair{p0, p0}, std::pair{p1 + up, p1}, std::pair{p1, p1}}) {
      v.push_back({p.x, p.y, p.z, n.x, n.y, n.z});
    }
    for (const Vec3& p : {up, p1 + up, p0 + up}) v.push_back({p.x, p.y, p.z, 0, 1, 0});
    for (const Vec3& p : {Vec3{}, p0, p1}) v.push_back({p.x, p.y, p.z, 0, -1, 0});
  }
  return v;
}

std::vector<Vertex> ground_vertices(float half_size) {
  std::vector<Vertex> v;
  const float s = half_size;
  add_quad(v, {-s, 0, s}, {s, 0, s}, {s, 0, -s}, {-s, 0, -s}, {0, 1, 0});
  return v;
}

}  // namespace cac::render
