// Strict number parsing and shortest round-trip formatting (see number.h).
#include "cac/base/number.h"

#include <cstdio>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"

namespace cac {

std::string_view trim(std::string_view s) {
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = s.find(sep, start);
    if (pos == std::string_view::npos) {
      out.push_back(s.substr(start));
      return out;
    }
    out.push_back(s.substr(start, pos - start));
    start = pos + 1;
  }
}

std::size_t for_each_number_line(const std::string& label, std::string_view text,
                                 const std::function<void(double)>& each) {
  std::size_t start = 0;
  std::size_t line_no = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    ++line_no;
    if (trim(line).empty()) {
      throw UsageError(label + " line " + std::to_string(line_no) +
                       ": empty line (expected one number per line)");
    }
    double v = 0.0;
    if (!parse_number(trim(line), v)) {
      throw UsageError(label + " line " + std::to_string(line_no) + ": '" + excerpt(line) +
                       "' is not a finite number");
    }
    each(v);
    start = end + 1;
  }
  return line_no;
}

std::vector<double> parse_number_lines(const std::string& label, std::string_view text) {
  std::vector<double> out;
  for_each_number_line(label, text, [&out](double v) { out.push_back(v); });
  return out;
}

void append_double(std::string& out, double v) {
  char buf[32];  // the longest shortest-form double is 24 characters
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? ptr : buf);
}

std::string format_double(double v) {
  std::string s;
  append_double(s, v);
  return s;
}

std::string format_significant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string format_fixed(double v, int decimals) {
  char buf[400];  // %f of the largest double has 309 digits before the point
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace cac
