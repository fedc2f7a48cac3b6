// Number text in and out, one way for the whole suite: strict parsing (the whole text must be
// the number, nothing else) and the shortest decimal form that reads back to the same double.
#pragma once

#include <charconv>
#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

namespace cac {

// Strips spaces, tabs and carriage returns at both ends.
std::string_view trim(std::string_view s);

// Splits at every `sep`; "" gives one empty item, "a," gives "a" and "".
std::vector<std::string_view> split(std::string_view s, char sep);

// True if all of `text` is one number of type T (std::from_chars grammar: no sign '+', no
// spaces, no hex prefix); floating-point values must also be finite. Leaves `out` unspecified
// when false.
template <class T>
bool parse_number(std::string_view text, T& out) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (ec != std::errc() || ptr != text.data() + text.size()) return false;
  if constexpr (std::is_floating_point_v<T>) return std::isfinite(out);
  return true;
}

// One finite number per line (a final newline does not start a line; blank lines are errors):
// the format of replay's force files. Throws UsageError "LABEL line N: ..." naming the line,
// quoting at most an excerpt of it.
std::vector<double> parse_number_lines(const std::string& label, std::string_view text);
// The same numbers passed to `each` in order, none kept: a reader whose memory must not grow
// with the input. Returns their count. Throws as parse_number_lines does, after the calls for
// the lines before the bad one (a caller that must not act on a bad file checks it first, with
// an `each` that does nothing).
std::size_t for_each_number_line(const std::string& label, std::string_view text,
                                 const std::function<void(double)>& each);

// Shortest decimal text that reads back as exactly `v` ("0.01", "1e-05", "inf", "nan").
std::string format_double(double v);
// The same, appended to `out` without a temporary string.
void append_double(std::string& out, double v);

// printf's "%.*g": `digits` significant digits, trailing zeros dropped ("0.3", "1e-05"). For
// files whose format predates the shortest form (and for rounded statistics).
std::string format_significant(double v, int digits);
// printf's "%.*f": `decimals` digits after the point ("1.250").
std::string format_fixed(double v, int decimals);

}  // namespace cac
