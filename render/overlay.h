// The 2D overlay of a frame (internal to render/): readouts of time, x, theta, V and the
// action, a trace of recent V and an action bar, laid out as coloured pixel rectangles.
// Pure CPU code, so its layout is testable without GL.
#pragma once

#include <vector>

#include "cac/render/font.h"
#include "cac/render/frame_info.h"
#include "cac/render/renderer.h"

namespace cac::render {

struct Rgba {
  float r = 0.0F, g = 0.0F, b = 0.0F, a = 1.0F;  // sRGB, alpha for blending
};

struct ColoredRect {
  font::PixelRect rect;
  Rgba color;
};

// Pixel size of one font pixel: 2 at 480 rows, so the text stays legible at any size.
int overlay_scale(int image_height);

// Rectangles in draw order (later ones over earlier ones), origin top-left.
std::vector<ColoredRect> build_overlay(const FrameInfo& frame, const SceneContext& scene, int width,
                                       int height);

}  // namespace cac::render
