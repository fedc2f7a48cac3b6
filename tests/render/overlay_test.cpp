// Overlay layout without GL: everything inside the image, the action bar's side follows the
// action's sign, and an unknown V still lays out.
#include "render/overlay.h"

#include <gtest/gtest.h>

namespace cac::render {
namespace {

void expect_inside(const std::vector<ColoredRect>& rects, int w, int h) {
  for (const auto& cr : rects) {
    EXPECT_GE(cr.rect.x, 0);
    EXPECT_GE(cr.rect.y, 0);
    EXPECT_LE(cr.rect.x + cr.rect.w, w);
    EXPECT_LE(cr.rect.y + cr.rect.h, h);
  }
}

TEST(Overlay, ScaleGrowsWithHeight) {
  EXPECT_EQ(overlay_scale(120), 1);
  EXPECT_EQ(overlay_scale(480), 2);
  EXPECT_EQ(overlay_scale(1080), 4);
}

TEST(Overlay, FitsInsideTheImage) {
  FrameInfo f;
  f.t = 123.45;
  f.state = {-2.345, 0.0, -0.5, 0.0};
  f.value = -0.75;
  f.action = -10.0;
  SceneContext s;
  s.value_trace = {-1.0, 0.0, 5.0, -7.0};  // out of range values are clamped to the panel
  s.caption = "CAC DT 0.01";
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{320, 240}, std::pair{1280, 720}}) {
    expect_inside(build_overlay(f, s, w, h), w, h);
  }
}

TEST(Overlay, ActionBarSideFollowsSign) {
  SceneContext s;
  const Rgba pos{0.35F, 0.85F, 0.4F, 1.0F};
  FrameInfo f;
  auto bar = [&](double action) {
    f.action = action;
    for (const auto& cr : build_overlay(f, s, 640, 480)) {
      if (cr.color.r == pos.r && cr.color.g == pos.g) return cr.rect;
    }
    return font::PixelRect{};
  };
  const font::PixelRect half = bar(5.0);
  const font::PixelRect full = bar(10.0);
  EXPECT_GT(half.w, 0);
  EXPECT_NEAR(full.w, 2 * half.w, 1);
  EXPECT_EQ(bar(-5.0).w, 0);  // negative actions use the other colour
}

TEST(Overlay, UnknownValueAndEmptyTrace) {
  FrameInfo f;  // value NaN by default
  SceneContext s;
  const auto rects = build_overlay(f, s, 640, 480);
  EXPECT_FALSE(rects.empty());
  expect_inside(rects, 640, 480);
}

}  // namespace
}  // namespace cac::render
