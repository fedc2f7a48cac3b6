// A hand-made 5x7 bitmap font for the frame overlay (digits, A-Z, a few symbols; lower case
// is drawn as upper case). Text becomes pixel rectangles, so it needs no texture.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace cac::render::font {

inline constexpr int kGlyphWidth = 5;   // [font pixels]
inline constexpr int kGlyphHeight = 7;  // [font pixels]
inline constexpr int kAdvance = 6;      // glyph width + one pixel of spacing
inline constexpr int kLineAdvance = 9;  // glyph height + two pixels of leading

// One row per entry, top row first; bit 4 is the leftmost pixel.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

// The glyph of `c`; characters outside the font map to '?'.
const Glyph& glyph(char c);
// True if `c` (after upper-casing) has its own glyph.
bool has_glyph(char c);

// An axis-aligned rectangle in image pixels, origin top-left, y down.
struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
};

// Appends the lit pixels of `text`, top-left corner at (x, y), each font pixel `scale` image
// pixels wide. Horizontal runs are merged into one rectangle to keep the vertex count low.
void layout_text(std::string_view text, int x, int y, int scale, std::vector<PixelRect>& out);

// Width in image pixels of `text` at `scale` (no trailing spacing).
int text_width(std::string_view text, int scale);

}  // namespace cac::render::font
