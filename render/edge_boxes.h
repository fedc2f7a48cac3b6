// Where a frame has geometric edges (internal to render/): the screen boxes of the scene's
// bodies, so multisampling can be confined to them. Pure CPU code, testable without GL.
#pragma once

#include <vector>

#include "cac/render/math3d.h"

namespace cac::render {

// Pixels x0 <= x < x1, y0 <= y < y1 in GL window coordinates (origin bottom-left).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  int area() const { return (x1 - x0) * (y1 - y0); }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const PixelBox&) const = default;
};

// The pixels a local axis-aligned box [lo, hi] can touch once transformed by `clip_from_local`
// (projection * view * model) into a width x height viewport, grown by `margin` pixels and
// clipped to the viewport. A corner at or behind the eye plane (clip w <= 0) gives the whole
// viewport: the projection of such a box is unbounded. Empty if the box is off screen.
PixelBox screen_box(const m3d::Mat4& clip_from_local, m3d::Vec3 lo, m3d::Vec3 hi, int width,
                    int height, int margin);

// Merges boxes while the merged box is no larger than the two it replaces together (the parts of
// one body, a tick on the rail), so overlapping boxes are drawn once and far apart ones (the
// rail's thin band and the cart) stay apart. Empty boxes are dropped. Every pixel of an input
// box lies in some output box.
std::vector<PixelBox> merge_boxes(std::vector<PixelBox> boxes);

}  // namespace cac::render
