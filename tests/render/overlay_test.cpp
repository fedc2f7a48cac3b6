// Overlay layout without GL: everything inside the image and something drawn in each corner,
// readouts that follow the frame, the action bar's side follows the action's sign, and an
// unknown V still lays out.
#include "cac/render/overlay.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cac::render {
namespace {

// The panel colour (render/overlay.cpp): panels are backgrounds, not content.
const Rgba kPanelColor{0.05F, 0.07F, 0.1F, 0.55F};

bool same_color(const Rgba& a, const Rgba& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

// Every pixel covered by a non-panel rectangle: the text, the trace, the bar and the marks.
std::set<std::pair<int, int>> glyph_pixels(const std::vector<ColoredRect>& rects) {
  std::set<std::pair<int, int>> out;
  for (const auto& cr : rects) {
    if (same_color(cr.color, kPanelColor)) continue;
    for (int y = cr.rect.y; y < cr.rect.y + cr.rect.h; ++y) {
      for (int x = cr.rect.x; x < cr.rect.x + cr.rect.w; ++x) out.emplace(x, y);
    }
  }
  return out;
}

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
    const auto rects = build_overlay(f, s, w, h);
    expect_inside(rects, w, h);
    // Something is drawn in every corner that has content: the readouts top-left, the caption
    // top-right, the V trace bottom-left, the action bar bottom-right (quadrants by the centre
    // of each rectangle; the panels themselves are not counted, only what is drawn on them).
    int quadrant_counts[2][2] = {{0, 0}, {0, 0}};
    for (const auto& cr : rects) {
      if (same_color(cr.color, kPanelColor) || cr.rect.w <= 0 || cr.rect.h <= 0) continue;
      const bool right = 2 * cr.rect.x + cr.rect.w > w;
      const bool bottom = 2 * cr.rect.y + cr.rect.h > h;
      ++quadrant_counts[bottom ? 1 : 0][right ? 1 : 0];
    }
    EXPECT_GT(quadrant_counts[0][0], 0) << w << "x" << h << ": no readouts";
    EXPECT_GT(quadrant_counts[0][1], 0) << w << "x" << h << ": no caption";
    EXPECT_GT(quadrant_counts[1][0], 0) << w << "x" << h << ": no V trace";
    EXPECT_GT(quadrant_counts[1][1], 0) << w << "x" << h << ": no action bar";
  }
}

// The readouts are text that follows the frame: a different time, position, angle, V or
// action draws different glyph pixels, and the caption adds its own.
TEST(Overlay, ReadoutsDrawTheFramesNumbers) {
  SceneContext s;
  FrameInfo f;
  f.t = 1.0;
  f.value = 0.5;
  const auto base = glyph_pixels(build_overlay(f, s, 640, 480));
  EXPECT_GT(base.size(), 0U);
  for (int field = 0; field < 5; ++field) {
    FrameInfo g = f;
    if (field == 0) g.t = 7.5;
    if (field == 1) g.state.x = -1.25;
    if (field == 2) g.state.theta = 0.3;
    if (field == 3) g.value = -0.75;
    if (field == 4) g.action = 8.0;
    EXPECT_NE(glyph_pixels(build_overlay(g, s, 640, 480)), base) << "field " << field;
  }
  s.caption = "CAC DT 0.01";
  EXPECT_GT(glyph_pixels(build_overlay(f, s, 640, 480)).size(), base.size());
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
  // ... which is drawn, as long as the positive bar, left of it.
  const Rgba neg{0.95F, 0.4F, 0.3F, 1.0F};
  f.action = -5.0;
  font::PixelRect left{};
  for (const auto& cr : build_overlay(f, s, 640, 480)) {
    if (same_color(cr.color, neg)) left = cr.rect;
  }
  EXPECT_NEAR(left.w, half.w, 1);
  EXPECT_LE(left.x + left.w, half.x + 1);
}

// The panel drawn behind the action bar: the panel-coloured rectangle that reaches the right
// margin at the bottom.
font::PixelRect action_panel(const std::vector<ColoredRect>& rects, int w) {
  font::PixelRect best;
  for (const auto& cr : rects) {
    if (cr.color.a < 1.0F && cr.rect.x + cr.rect.w > w / 2 && cr.rect.y > 0 && cr.rect.x > 0 &&
        cr.rect.y >= best.y && cr.rect.x + cr.rect.w >= best.x + best.w) {
      best = cr.rect;
    }
  }
  return best;
}

TEST(Overlay, ActionLabelCarriesItsUnitAndFitsItsPanel) {
  for (const auto& [label, unit] : {std::pair{"A", "M/S^2"}, std::pair{"F", "N"}}) {
    SceneContext s;
    s.action_label = label;
    s.action_unit = unit;
    s.action_max = 10.0;
    FrameInfo f;
    f.action = -10.0;  // the widest label: "A -10.00 M/S^2"
    for (const auto& [w, h] : {std::pair{640, 480}, std::pair{320, 240}}) {
      const auto rects = build_overlay(f, s, w, h);
      expect_inside(rects, w, h);
      const int scale = overlay_scale(h);
      const std::string text = std::string(label) + " -10.00 " + unit;
      const font::PixelRect panel = action_panel(rects, w);
      EXPECT_GE(panel.w, font::text_width(text, scale)) << text;
      // The unit's glyphs are drawn: the panel holds exactly the text's lit pixel runs, plus the
      // bar's zero line, bar and centre mark.
      std::vector<font::PixelRect> glyphs;
      font::layout_text(text, 0, 0, scale, glyphs);
      int inside = 0;
      for (const auto& cr : rects) {
        const auto& r = cr.rect;
        inside += r.x >= panel.x && r.x + r.w <= panel.x + panel.w && r.y >= panel.y &&
                  r.y + r.h <= panel.y + panel.h && !(r.x == panel.x && r.w == panel.w);
      }
      EXPECT_EQ(inside, static_cast<int>(glyphs.size()) + 3) << text;
    }
  }
}

TEST(Overlay, TraceScaleKeepsThePlotSize) {
  const Rgba trace{0.45F, 0.85F, 1.0F, 1.0F};
  auto plot_columns = [&](double lo, double hi) {
    SceneContext s;
    s.value_min = lo;
    s.value_max = hi;
    s.value_trace = {lo, hi, 0.5 * (lo + hi)};
    int columns = 0;
    for (const auto& cr : build_overlay(FrameInfo{}, s, 640, 480)) {
      columns += cr.color.r == trace.r && cr.color.g == trace.g && cr.color.b == trace.b;
    }
    return columns;
  };
  // One trace rectangle per plot column, whatever the labels' widths ("+0.02" or "-1.2e+03").
  const int narrow = plot_columns(-0.04, 0.02);
  EXPECT_GT(narrow, 100);
  EXPECT_EQ(plot_columns(-1234.0, 5.0), narrow);
  EXPECT_EQ(plot_columns(-20.0, 20.0), narrow);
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
