// The bitmap font: coverage of the characters the overlay uses, fallback, and layout maths.
#include "cac/render/font.h"

#include <gtest/gtest.h>

#include <string>

namespace cac::render::font {
namespace {

TEST(Font, CoversOverlayCharacters) {
  for (const char c : std::string("0123456789 ABCDEFGHIJKLMNOPQRSTUVWXYZ+-.,:=/()%_?")) {
    EXPECT_TRUE(has_glyph(c)) << "'" << c << "'";
  }
  EXPECT_TRUE(has_glyph('t'));  // lower case drawn as upper case
  EXPECT_EQ(glyph('t'), glyph('T'));
}

TEST(Font, UnknownCharactersFallBackToQuestionMark) {
  EXPECT_FALSE(has_glyph('@'));
  EXPECT_EQ(glyph('@'), glyph('?'));
}

TEST(Font, GlyphsUseOnlyFiveColumns) {
  for (const char c : std::string("0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ+-.:=/()%")) {
    for (const auto row : glyph(c)) EXPECT_EQ(row >> kGlyphWidth, 0) << "'" << c << "'";
  }
}

TEST(Font, SpaceHasNoPixelsAndDigitsDo) {
  std::vector<PixelRect> rects;
  layout_text(" ", 0, 0, 1, rects);
  EXPECT_TRUE(rects.empty());
  layout_text("8", 10, 20, 2, rects);
  ASSERT_FALSE(rects.empty());
  for (const auto& r : rects) {
    EXPECT_GE(r.x, 10);
    EXPECT_LE(r.x + r.w, 10 + kGlyphWidth * 2);
    EXPECT_GE(r.y, 20);
    EXPECT_LE(r.y + r.h, 20 + kGlyphHeight * 2);
  }
}

TEST(Font, RunsAreMerged) {
  // '-' is one run of five pixels: one rectangle, not five.
  std::vector<PixelRect> rects;
  layout_text("-", 0, 0, 3, rects);
  ASSERT_EQ(rects.size(), 1U);
  EXPECT_EQ(rects[0].w, kGlyphWidth * 3);
  EXPECT_EQ(rects[0].h, 3);
}

TEST(Font, TextWidth) {
  EXPECT_EQ(text_width("", 2), 0);
  EXPECT_EQ(text_width("A", 1), kGlyphWidth);
  EXPECT_EQ(text_width("AB", 2), (kAdvance + kGlyphWidth) * 2);
}

}  // namespace
}  // namespace cac::render::font
