// Tests of base/number.h: strict parsing and shortest round-trip formatting.
#include "cac/base/number.h"

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac {
namespace {

TEST(Number, ParsesOnlyWholeFiniteNumbers) {
  double d = 0;
  EXPECT_TRUE(parse_number("0.01", d));
  EXPECT_EQ(d, 0.01);
  EXPECT_TRUE(parse_number("-1e-3", d));
  EXPECT_EQ(d, -1e-3);
  for (const char* bad : {"", " 1", "1 ", "1x", "nan", "inf", "-inf", "1e999", "+1", "0x10"}) {
    EXPECT_FALSE(parse_number(bad, d)) << bad;
  }
  int i = 0;
  EXPECT_TRUE(parse_number("-42", i));
  EXPECT_EQ(i, -42);
  EXPECT_FALSE(parse_number("1.5", i));
  EXPECT_FALSE(parse_number("99999999999", i));
  std::uint64_t u = 0;
  EXPECT_FALSE(parse_number("-1", u));
  EXPECT_TRUE(parse_number("18446744073709551615", u));
  EXPECT_FALSE(parse_number("18446744073709551616", u));
}

TEST(Number, FormatsShortestRoundTrip) {
  EXPECT_EQ(format_double(0.01), "0.01");
  EXPECT_EQ(format_double(1e-5), "1e-05");
  EXPECT_EQ(format_double(2.0), "2");
  EXPECT_EQ(format_double(-0.0025), "-0.0025");
  // std::to_string's "-0.000000" and 309 digits of 1e308 are what messages printed before.
  EXPECT_EQ(format_double(-1e-7), "-1e-07");
  EXPECT_EQ(format_double(1e308), "1e+308");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()}) {
    double back = 0;
    ASSERT_TRUE(parse_number(format_double(v), back));
    EXPECT_EQ(back, v);
  }
  std::string s = "x=";
  append_double(s, 0.5);
  EXPECT_EQ(s, "x=0.5");
}

TEST(Number, FormatsFixedDigitCounts) {
  EXPECT_EQ(format_significant(0.1 + 0.2, 6), "0.3");
  EXPECT_EQ(format_significant(1e-5, 6), "1e-05");
  EXPECT_EQ(format_significant(123456789.0, 9), "123456789");
  EXPECT_EQ(format_significant(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(format_fixed(1.25, 3), "1.250");
  EXPECT_EQ(format_fixed(0.0004, 3), "0.000");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::max(), 3).size(), 309U + 4U);
}

TEST(Number, TrimAndSplit) {
  EXPECT_EQ(trim(" \ta b\r "), "a b");
  EXPECT_EQ(trim(""), "");
  const auto parts = split("a,,b,", ',');
  ASSERT_EQ(parts.size(), 4U);
  EXPECT_EQ(parts[0], "a");
  EXPECT_EQ(parts[1], "");
  EXPECT_EQ(parts[2], "b");
  EXPECT_EQ(parts[3], "");
  EXPECT_EQ(split("", ',').size(), 1U);
}

}  // namespace
}  // namespace cac

namespace cac {
namespace {

TEST(NumberLines, ReadsOneNumberPerLine) {
  EXPECT_EQ(parse_number_lines("f", "1\n-2.5\n 3 \r\n"), (std::vector<double>{1, -2.5, 3}));
  EXPECT_EQ(parse_number_lines("f", "7"), (std::vector<double>{7}));
  EXPECT_TRUE(parse_number_lines("f", "").empty());
  // The streaming form reads the same numbers, keeping none.
  std::vector<double> seen;
  EXPECT_EQ(for_each_number_line("f", "1\n-2.5\n 3 \r\n", [&](double v) { seen.push_back(v); }),
            3U);
  EXPECT_EQ(seen, (std::vector<double>{1, -2.5, 3}));
  EXPECT_THROW(for_each_number_line("f", "1\nx\n", [](double) {}), UsageError);
}

TEST(NumberLines, NamesTheLineAndQuotesAnExcerpt) {
  const auto why = [](std::string_view text) {
    try {
      parse_number_lines("--forces x", text);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(why("1\n\n2\n"), "--forces x line 2: empty line (expected one number per line)");
  EXPECT_EQ(why("1\nnan\n"), "--forces x line 2: 'nan' is not a finite number");
  EXPECT_EQ(why(std::string(100, '9') + "x"),
            "--forces x line 1: '" + std::string(60, '9') + "...' is not a finite number");
  EXPECT_EQ(why(std::string("\x01\xff", 2)),
            "--forces x line 1: '\\x01\\xff' is not a finite number");
}

}  // namespace
}  // namespace cac
