// Tests of base/excerpt.h: quoted input is printable ASCII and bounded in length; a path keeps its
// end; terminal text keeps lines and UTF-8 but no control byte.
#include "cac/base/excerpt.h"

#include <string>

#include <gtest/gtest.h>

namespace cac {
namespace {

TEST(Excerpt, KeepsShortPrintableText) { EXPECT_EQ(excerpt("0.5e-3 abc"), "0.5e-3 abc"); }

TEST(Excerpt, EscapesEveryNonPrintableByte) {
  EXPECT_EQ(excerpt(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(excerpt("\x7f\x80\xff\n\t"), "\\x7f\\x80\\xff\\x0a\\x09");
}

TEST(Excerpt, CutsLongTextWithAnEllipsis) {
  const std::string line(100000, '7');
  const std::string e = excerpt(line);
  EXPECT_EQ(e, std::string(kExcerptChars, '7') + "...");
  EXPECT_EQ(excerpt("abcdef", 3), "abc...");
  EXPECT_EQ(excerpt("abc", 3), "abc");
}

TEST(Excerpt, NeverExceedsTheBoundByMoreThanOneEscape) {
  const std::string binary(1000, '\x01');
  EXPECT_LE(excerpt(binary).size(), kExcerptChars + 4 + 3);
}

TEST(ExcerptPath, AShortPathIsWhole) {
  const std::string p = "/tmp/x/run.OzxpS3/clone/build/test_out/summarize/nowhere.csv";
  EXPECT_EQ(excerpt_path(p), p);
}

TEST(ExcerptPath, ALongPathLosesItsMiddleNeverItsName) {
  // The case: the file's name is what the user needs.
  const std::string p = "/home/" + std::string(1000, 'd') + "/build/test_out/nowhere.csv";
  const std::string e = excerpt_path(p);
  EXPECT_LE(e.size(), kPathChars);
  EXPECT_EQ(e.substr(0, 6), "/home/");
  EXPECT_NE(e.find("..."), std::string::npos);
  EXPECT_TRUE(e.ends_with("dd/build/test_out/nowhere.csv")) << e;
}

TEST(ExcerptPath, EscapesAndNeverCutsAnEscapeInTwo) {
  EXPECT_EQ(excerpt_path("a\nb"), "a\\x0ab");
  const std::string binary(1000, '\x01');
  for (std::size_t max : {10U, 11U, 12U, 13U, 50U}) {
    const std::string e = excerpt_middle(binary, max);
    EXPECT_LE(e.size(), max);
    // Only whole \x01 units around the ellipsis.
    const std::size_t dots = e.find("...");
    ASSERT_NE(dots, std::string::npos);
    EXPECT_EQ(dots % 4, 0U) << e;
    EXPECT_EQ((e.size() - dots - 3) % 4, 0U) << e;
  }
}

TEST(ExcerptMiddle, KeepsBothEndsOfALongMessage) {
  const std::string msg = "--csv " + std::string(5000, 'p') + ": exists; --overwrite replaces it";
  const std::string e = excerpt_middle(msg, 1000);
  EXPECT_LE(e.size(), 1000U);
  EXPECT_EQ(e.substr(0, 6), "--csv ");
  EXPECT_TRUE(e.ends_with("pp: exists; --overwrite replaces it")) << e;
}

TEST(TerminalText, KeepsLinesTabsAndUtf8) {
  EXPECT_EQ(terminal_text("a\tb\nc \xc2\xb1 \xe2\x89\xa5 \xf0\x9f\x98\x80\n"),
            "a\tb\nc \xc2\xb1 \xe2\x89\xa5 \xf0\x9f\x98\x80\n");
}

TEST(TerminalText, EscapesEveryByteThatCouldSteerTheTerminal) {
  // NUL, ESC (a CSI sequence), CR (overwrites the line), BEL, DEL, the C1 CSI as UTF-8 (U+009B),
  // a raw C1 byte, an overlong '/', a surrogate, a cut sequence.
  EXPECT_EQ(terminal_text(std::string("x\0y", 3)), "x\\x00y");
  EXPECT_EQ(terminal_text("\x1b[2J\r\a\x7f"), "\\x1b[2J\\x0d\\x07\\x7f");
  EXPECT_EQ(terminal_text("\xc2\x9b"), "\\xc2\\x9b");
  EXPECT_EQ(terminal_text("\x9b"), "\\x9b");
  EXPECT_EQ(terminal_text("\xc0\xaf"), "\\xc0\\xaf");
  EXPECT_EQ(terminal_text("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(terminal_text("\xe2\x89"), "\\xe2\\x89");
}

}  // namespace
}  // namespace cac
