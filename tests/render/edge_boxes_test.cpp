// Screen boxes of bodies: a projected box lands where the projection puts its corners, bodies
// behind the eye or off screen are handled, and merging keeps every pixel covered.
#include "cac/render/edge_boxes.h"

#include <gtest/gtest.h>

#include <random>

namespace cac::render {
namespace {

using m3d::Mat4;
using m3d::Vec3;

// An orthographic map of x, y in [-1, 1] onto the whole viewport (clip w = 1).
const Mat4 kIdentity = Mat4::identity();

TEST(EdgeBoxes, IdentityMapsNdcToPixels) {
  // x in [-0.5, 0.5] of NDC is the middle half of 100 px: [25, 75], y likewise of 80 px.
  const PixelBox b = screen_box(kIdentity, {-0.5F, -0.5F, 0}, {0.5F, 0.5F, 0}, 100, 80, 0);
  EXPECT_EQ(b, (PixelBox{25, 20, 75, 60}));
  const PixelBox m = screen_box(kIdentity, {-0.5F, -0.5F, 0}, {0.5F, 0.5F, 0}, 100, 80, 3);
  EXPECT_EQ(m, (PixelBox{22, 17, 78, 63}));
}

TEST(EdgeBoxes, FractionalCornersRoundOutwards) {
  // NDC 0.013 of 100 px is pixel 50.65: the box starts at 50 and ends at 51.
  const PixelBox b = screen_box(kIdentity, {0.013F, 0.013F, 0}, {0.013F, 0.013F, 0}, 100, 100, 0);
  EXPECT_EQ(b, (PixelBox{50, 50, 51, 51}));
}

TEST(EdgeBoxes, ClippedToTheViewportAndEmptyOffScreen) {
  const PixelBox b = screen_box(kIdentity, {-3, -3, 0}, {0, 0, 0}, 100, 100, 2);
  EXPECT_EQ(b, (PixelBox{0, 0, 52, 52}));
  EXPECT_TRUE(screen_box(kIdentity, {2, 2, 0}, {3, 3, 0}, 100, 100, 2).empty());
  // Far beyond the int range: still clamped, not overflowed.
  EXPECT_TRUE(screen_box(kIdentity, {1e20F, 0, 0}, {2e20F, 1, 0}, 100, 100, 2).empty());
}

TEST(EdgeBoxes, BehindTheEyeIsTheWholeViewport) {
  const Mat4 persp = m3d::perspective(0.5F, 1.0F, 0.1F, 100.0F);  // looks down -z
  const PixelBox whole{0, 0, 64, 48};
  EXPECT_EQ(screen_box(persp, {-1, -1, -5}, {1, 1, 5}, 64, 48, 2), whole);  // straddles the eye
  // In front of the eye a box's projection is bounded by its corners'.
  const PixelBox front = screen_box(persp, {-0.1F, -0.1F, -5}, {0.1F, 0.1F, -4}, 64, 48, 0);
  EXPECT_FALSE(front.empty());
  EXPECT_LT(front.area(), whole.area());
}

TEST(EdgeBoxes, MergesOverlapsKeepsFarBoxesApart) {
  // Two overlapping parts of one body merge; a thin band far from them stays alone.
  const std::vector<PixelBox> out =
      merge_boxes({{10, 10, 30, 40}, {15, 20, 35, 45}, {0, 100, 640, 110}, {5, 5, 5, 9}});
  ASSERT_EQ(out.size(), 2U);
  EXPECT_EQ(out[0], (PixelBox{10, 10, 35, 45}));
  EXPECT_EQ(out[1], (PixelBox{0, 100, 640, 110}));
  // A box inside another disappears into it.
  EXPECT_EQ(merge_boxes({{0, 0, 100, 10}, {20, 2, 30, 8}}),
            (std::vector<PixelBox>{{0, 0, 100, 10}}));
}

TEST(EdgeBoxes, MergedBoxesCoverEveryInputPixel) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pos(0, 90);
  std::uniform_int_distribution<int> size(1, 30);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<PixelBox> in;
    for (int i = 0; i < 12; ++i) {
      const int x = pos(rng), y = pos(rng);
      in.push_back({x, y, x + size(rng), y + size(rng)});
    }
    const std::vector<PixelBox> out = merge_boxes(in);
    int out_area = 0;
    for (const PixelBox& b : out) out_area += b.area();
    int in_area = 0;
    for (const PixelBox& b : in) in_area += b.area();
    EXPECT_LE(out_area, in_area);  // a merge never grows the total area
    for (const PixelBox& b : in) {
      for (int y = b.y0; y < b.y1; ++y) {
        for (int x = b.x0; x < b.x1; ++x) {
          bool covered = false;
          for (const PixelBox& o : out) covered |= x >= o.x0 && x < o.x1 && y >= o.y0 && y < o.y1;
          ASSERT_TRUE(covered) << x << "," << y;
        }
      }
    }
  }
}

}  // namespace
}  // namespace cac::render
