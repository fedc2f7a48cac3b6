// Screen boxes of bodies and their greedy merge (render/edge_boxes.h).
#include "cac/render/edge_boxes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace cac::render {

namespace {

// Clip-space w below which a corner counts as at or behind the eye.
constexpr float kMinClipW = 1e-6F;

PixelBox bounding_union(const PixelBox& a, const PixelBox& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

}  // namespace

PixelBox screen_box(const m3d::Mat4& clip_from_local, m3d::Vec3 lo, m3d::Vec3 hi, int width,
                    int height, int margin) {
  const PixelBox whole{0, 0, width, height};
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float min_x = kInf, min_y = kInf, max_x = -kInf, max_y = -kInf;
  for (int corner = 0; corner < 8; ++corner) {
    const std::array<float, 4> p = {(corner & 1) != 0 ? hi.x : lo.x,
                                    (corner & 2) != 0 ? hi.y : lo.y,
                                    (corner & 4) != 0 ? hi.z : lo.z, 1.0F};
    std::array<float, 4> c{};
    for (int row = 0; row < 4; ++row) {
      for (int k = 0; k < 4; ++k) {
        c[static_cast<std::size_t>(row)] +=
            clip_from_local.at(row, k) * p[static_cast<std::size_t>(k)];
      }
    }
    if (!(c[3] > kMinClipW)) return whole;
    // NDC [-1, 1] to window pixels, as glViewport(0, 0, width, height) maps them.
    const float x = (c[0] / c[3] * 0.5F + 0.5F) * static_cast<float>(width);
    const float y = (c[1] / c[3] * 0.5F + 0.5F) * static_cast<float>(height);
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  }
  if (!std::isfinite(min_x + max_x + min_y + max_y)) return whole;
  // Margins and clamping in float: a body far off screen must not overflow the int conversion.
  const auto m = static_cast<float>(margin);
  auto clamp_to = [](float v, int limit) {
    return static_cast<int>(std::clamp(v, 0.0F, static_cast<float>(limit)));
  };
  const PixelBox b{clamp_to(std::floor(min_x) - m, width), clamp_to(std::floor(min_y) - m, height),
                   clamp_to(std::ceil(max_x) + m, width), clamp_to(std::ceil(max_y) + m, height)};
  if (b.empty()) return {};
  return b;
}

std::vector<PixelBox> merge_boxes(std::vector<PixelBox> boxes) {
  std::erase_if(boxes, [](const PixelBox& b) { return b.empty(); });
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < boxes.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const PixelBox u = bounding_union(boxes[i], boxes[j]);
        if (u.area() <= boxes[i].area() + boxes[j].area()) {
          boxes[i] = u;
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
          break;
        }
      }
    }
  }
  return boxes;
}

}  // namespace cac::render
