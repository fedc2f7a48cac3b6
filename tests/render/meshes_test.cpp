// Tests of render/meshes.cpp: closed, consistently wound meshes with the volumes, areas and
// normals of their solids.
#include "cac/render/meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cac::render {
namespace {

struct P {
  double x, y, z;
};
P pos(const Vertex& v) { return {v.px, v.py, v.pz}; }
P cross(P a, P b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
P sub(P a, P b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(P a, P b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Divergence theorem: for a closed mesh with every triangle counter-clockwise seen from
// outside, sum a.(b x c) / 6 is the enclosed volume (negative if the winding is inverted,
// off if a face is missing or doubled).
double signed_volume(const std::vector<Vertex>& v) {
  double vol = 0.0;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) {
    vol += dot(pos(v[i]), cross(pos(v[i + 1]), pos(v[i + 2]))) / 6.0;
  }
  return vol;
}

// Every triangle's winding normal points the way its stored normals do, which are unit long.
void expect_winding_matches_normals(const std::vector<Vertex>& v) {
  ASSERT_EQ(v.size() % 3, 0U);
  for (std::size_t i = 0; i < v.size(); i += 3) {
    const P face = cross(sub(pos(v[i + 1]), pos(v[i])), sub(pos(v[i + 2]), pos(v[i])));
    for (std::size_t k = i; k < i + 3; ++k) {
      const P n{v[k].nx, v[k].ny, v[k].nz};
      EXPECT_NEAR(dot(n, n), 1.0, 1e-6) << "vertex " << k;
      EXPECT_GT(dot(face, n), 0.0) << "triangle " << i / 3;
    }
  }
}

TEST(Meshes, CubeIsAClosedUnitCube) {
  const auto v = cube_vertices();
  EXPECT_EQ(v.size(), 36U);  // 6 faces x 2 triangles
  expect_winding_matches_normals(v);
  EXPECT_NEAR(signed_volume(v), 1.0, 1e-6);
  for (const Vertex& p : v) {
    EXPECT_FLOAT_EQ(std::fabs(p.px), 0.5F);
    EXPECT_FLOAT_EQ(std::fabs(p.py), 0.5F);
    EXPECT_FLOAT_EQ(std::fabs(p.pz), 0.5F);
  }
}

TEST(Meshes, CylinderIsAClosedPrismOfTheInscribedPolygon) {
  constexpr int kSegments = 24;
  const auto v = cylinder_vertices();
  EXPECT_EQ(v.size(), static_cast<std::size_t>(kSegments * 12));  // side 6 + two caps 3 each
  expect_winding_matches_normals(v);
  // Height 1 times the area of a regular 24-gon inscribed in the unit circle.
  const double polygon_area = kSegments / 2.0 * std::sin(2.0 * std::numbers::pi / kSegments);
  EXPECT_NEAR(signed_volume(v), polygon_area, 1e-5);
  for (const Vertex& p : v) {
    EXPECT_GE(p.py, 0.0F);
    EXPECT_LE(p.py, 1.0F);
    if (p.ny == 0.0F) {  // a side vertex: its normal is its own radial direction
      EXPECT_NEAR(p.nx, p.px, 1e-6);
      EXPECT_NEAR(p.nz, p.pz, 1e-6);
    }
  }
}

TEST(Meshes, GroundIsAnUpFacingSquare) {
  constexpr float kHalf = 3.0F;
  const auto v = ground_vertices(kHalf);
  ASSERT_EQ(v.size(), 6U);
  expect_winding_matches_normals(v);
  double area = 0.0;
  for (std::size_t i = 0; i < v.size(); i += 3) {
    area += cross(sub(pos(v[i + 1]), pos(v[i])), sub(pos(v[i + 2]), pos(v[i]))).y / 2.0;
  }
  EXPECT_NEAR(area, 4.0 * kHalf * kHalf, 1e-9);
  for (const Vertex& p : v) EXPECT_EQ(p.py, 0.0F);
}

}  // namespace
}  // namespace cac::render
