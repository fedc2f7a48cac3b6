// Overlay layout: a readout panel top-left, an optional caption top-right, a V trace with its
// scale bottom-left and an action bar with the action's unit bottom-right. Numbers use fixed
// formats so frames of the same episode are byte-identical.
#include "cac/render/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace cac::render {

namespace {

constexpr int kReferenceRows = 240;  // image rows per unit of overlay scale
constexpr int kMargin = 6;           // [font px] from the image border
constexpr int kPad = 3;              // [font px] inside panels
constexpr Rgba kPanel{0.05F, 0.07F, 0.1F, 0.55F};
constexpr Rgba kText{0.97F, 0.97F, 0.95F, 1.0F};
constexpr Rgba kDim{0.7F, 0.74F, 0.8F, 1.0F};
constexpr Rgba kTrace{0.45F, 0.85F, 1.0F, 1.0F};
constexpr Rgba kZeroLine{0.6F, 0.6F, 0.6F, 0.6F};
constexpr Rgba kActionPos{0.35F, 0.85F, 0.4F, 1.0F};
constexpr Rgba kActionNeg{0.95F, 0.4F, 0.3F, 1.0F};
constexpr double kTraceWidthFraction = 0.36;   // of the image width
constexpr double kTraceHeightFraction = 0.16;  // of the image height
constexpr double kBarWidthFraction = 0.26;
constexpr int kBarHeight = 6;  // [font px]

void add_text(std::vector<ColoredRect>& out, const std::string& text, int x, int y, int scale,
              Rgba color) {
  std::vector<font::PixelRect> rects;
  font::layout_text(text, x, y, scale, rects);
  for (const auto& r : rects) out.push_back({r, color});
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A trace scale value in at most six characters: two decimals below 10, fewer above.
std::string scale_label(double v) {
  constexpr double kTwoDecimalsBelow = 9.995;  // rounds to 10.00 from here on
  constexpr double kOneDecimalBelow = 99.95;
  if (std::abs(v) < kTwoDecimalsBelow) return format("%+.2f", v);
  if (std::abs(v) < kOneDecimalBelow) return format("%+.1f", v);
  return format("%+.2g", v);
}

void add_trace(std::vector<ColoredRect>& out, const SceneContext& scene, int width, int height,
               int s) {
  const double lo = scene.value_min;
  const double hi = scene.value_max > scene.value_min ? scene.value_max : scene.value_min + 1.0;
  // The scale: the plot's top and bottom values left of it, "V" between them (no trace, no
  // scale: "V" on top). The panel grows by the labels' width, so the plot keeps its size.
  const bool scaled = !scene.value_trace.empty();
  const std::string top_label = scaled ? scale_label(hi) : "";
  const std::string bottom_label = scaled ? scale_label(lo) : "";
  const int label_w = std::max({font::text_width("V", s), font::text_width(top_label, s),
                                font::text_width(bottom_label, s)});
  const int w = static_cast<int>(width * kTraceWidthFraction) + label_w - font::kGlyphWidth * s;
  const int h = static_cast<int>(height * kTraceHeightFraction);
  const int x0 = kMargin * s;
  const int y0 = height - kMargin * s - h;
  out.push_back({{x0, y0, w, h}, kPanel});
  const int plot_x = x0 + kPad * s + label_w + 2 * s;
  const int plot_w = w - (plot_x - x0) - kPad * s;
  const int plot_top = y0 + kPad * s;
  const int plot_h = h - 2 * kPad * s;
  const int label_x = x0 + kPad * s;
  if (scaled) {
    add_text(out, top_label, label_x, plot_top, s, kDim);
    add_text(out, "V", label_x, plot_top + (plot_h - font::kGlyphHeight * s) / 2, s, kDim);
    add_text(out, bottom_label, label_x, plot_top + plot_h - font::kGlyphHeight * s, s, kDim);
  } else {
    add_text(out, "V", label_x, plot_top, s, kDim);
  }
  auto to_y = [&](double v) {
    const double u = std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
    return plot_top + static_cast<int>(std::lround((1.0 - u) * (plot_h - s)));
  };
  if (lo < 0.0 && hi > 0.0) out.push_back({{plot_x, to_y(0.0), plot_w, 1}, kZeroLine});

  const auto& trace = scene.value_trace;
  const std::size_t n = trace.size();
  if (n == 0 || plot_w <= 0) return;
  // One column per pixel: the latest sample sits at the right edge, older ones scroll left.
  int prev_y = -1;
  for (int col = 0; col < plot_w; ++col) {
    const double pos =
        (n == 1) ? 0.0
                 : static_cast<double>(col) / std::max(plot_w - 1, 1) * static_cast<double>(n - 1);
    // Linear interpolation between samples: a smooth line however few samples there are.
    const auto i0 = static_cast<std::size_t>(pos);
    const std::size_t i1 = std::min(i0 + 1, n - 1);
    const double u = pos - static_cast<double>(i0);
    const double v = trace[i0] + (trace[i1] - trace[i0]) * u;
    if (!std::isfinite(v)) {
      prev_y = -1;
      continue;
    }
    const int y = to_y(v);
    // A vertical run joins this column to the previous one so steep changes stay connected.
    const int top = prev_y < 0 ? y : std::min(y, prev_y);
    const int bottom = prev_y < 0 ? y : std::max(y, prev_y);
    out.push_back({{plot_x + col, top, 1, bottom - top + s}, kTrace});  // s px thick
    prev_y = y;
  }
  if (std::isfinite(trace.back())) {
    out.push_back({{plot_x + plot_w - 2 * s, to_y(trace.back()) - s, 3 * s, 3 * s}, kText});
  }
}

void add_action_bar(std::vector<ColoredRect>& out, const FrameInfo& frame,
                    const SceneContext& scene, int width, int height, int s) {
  const double max = scene.action_max > 0.0 ? scene.action_max : 1.0;
  auto label = [&](double a) {
    return scene.action_label + format(" %+6.2f", a) +
           (scene.action_unit.empty() ? "" : " " + scene.action_unit);
  };
  // Wide enough for the label at either end of the bar, so the panel keeps one width.
  const int w = std::max(static_cast<int>(width * kBarWidthFraction),
                         font::text_width(label(-max), s) + 2 * kPad * s);
  const int h = (kBarHeight + 2 * kPad + font::kLineAdvance) * s;
  const int x0 = width - kMargin * s - w;
  const int y0 = height - kMargin * s - h;
  out.push_back({{x0, y0, w, h}, kPanel});
  add_text(out, label(frame.action), x0 + kPad * s, y0 + kPad * s, s, kDim);
  const int bar_y = y0 + (kPad + font::kLineAdvance) * s;
  const int bar_w = w - 2 * kPad * s;
  const int centre = x0 + kPad * s + bar_w / 2;
  out.push_back({{x0 + kPad * s, bar_y + kBarHeight * s / 2, bar_w, 1}, kZeroLine});
  const double u = std::clamp(frame.action / max, -1.0, 1.0);
  const int len = static_cast<int>(std::lround(std::abs(u) * bar_w / 2));
  if (len > 0) {
    const int left = u > 0 ? centre : centre - len;
    out.push_back({{left, bar_y, len, kBarHeight * s}, u > 0 ? kActionPos : kActionNeg});
  }
  out.push_back({{centre, bar_y - s, 1 * s, kBarHeight * s + 2 * s}, kText});
}

}  // namespace

int overlay_scale(int image_height) { return std::max(1, image_height / kReferenceRows); }

std::vector<ColoredRect> build_overlay(const FrameInfo& frame, const SceneContext& scene, int width,
                                       int height) {
  std::vector<ColoredRect> out;
  const int s = overlay_scale(height);
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;

  const std::string lines[] = {
      format("T     %6.2f S", frame.t),
      format("X     %+6.3f M", frame.state.x),
      // Wrapped into [-180, 180]: a swing-up turns the pole through full circles.
      format("THETA %+6.2f DEG",
             std::remainder(frame.state.theta, 2.0 * std::numbers::pi) * kDegPerRad),
      frame.has_value() ? format("V     %+7.3f", frame.value) : std::string("V         --"),
  };
  int text_w = 0;
  for (const auto& l : lines) text_w = std::max(text_w, font::text_width(l, s));
  const int panel_x = kMargin * s;
  const int panel_y = kMargin * s;
  const int line_h = font::kLineAdvance * s;
  const int n_lines = static_cast<int>(std::size(lines));
  out.push_back({{panel_x, panel_y, text_w + 2 * kPad * s,
                  n_lines * line_h - (font::kLineAdvance - font::kGlyphHeight) * s + 2 * kPad * s},
                 kPanel});
  for (int i = 0; i < n_lines; ++i) {
    add_text(out, lines[i], panel_x + kPad * s, panel_y + kPad * s + i * line_h, s, kText);
  }

  if (!scene.caption.empty()) {
    const int cw = font::text_width(scene.caption, s);
    const int cx = width - kMargin * s - cw - 2 * kPad * s;
    out.push_back({{cx, panel_y, cw + 2 * kPad * s, (font::kGlyphHeight + 2 * kPad) * s}, kPanel});
    add_text(out, scene.caption, cx + kPad * s, panel_y + kPad * s, s, kText);
  }

  add_trace(out, scene, width, height, s);
  add_action_bar(out, frame, scene, width, height, s);
  return out;
}

}  // namespace cac::render
