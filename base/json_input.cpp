// Strict JSON parsing of input files (see json_input.h): nlohmann's parser with a callback that
// tracks the keys of every open object and the nesting depth; and the checked conversion of
// the values read from them.
#include "cac/base/json_input.h"

#include <cmath>
#include <set>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/fileio.h"
#include "cac/base/number.h"

namespace cac {

namespace {

// Characters of the parser's own message kept: it quotes the token it stopped at.
constexpr std::size_t kParserMessageChars = 160;

// The keys seen so far in each open object or array (arrays have none), innermost last.
class KeyTracker {
 public:
  bool operator()(int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        if (static_cast<std::size_t>(depth) >= kMaxJsonDepth) {
          throw UsageError("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        }
        open_.emplace_back();
        break;
      case E::object_end:
      case E::array_end:
        if (!open_.empty()) open_.pop_back();
        break;
      case E::key:
        if (!open_.empty() && !open_.back().insert(parsed.get<std::string>()).second) {
          throw UsageError("duplicate key '" + excerpt(parsed.get<std::string>()) + "'");
        }
        break;
      case E::value:
        break;
    }
    return true;
  }

 private:
  std::vector<std::set<std::string>> open_;
};

}  // namespace

nlohmann::json parse_json_input(std::string_view text) {
  KeyTracker keys;
  try {
    return nlohmann::json::parse(
        text.begin(), text.end(),
        [&keys](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
          return keys(depth, event, parsed);
        });
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double ("1e999").
    throw UsageError(excerpt(e.what(), kParserMessageChars));
  }
}

nlohmann::json read_json_object(const std::filesystem::path& file, std::string_view what) {
  const std::string text = read_file(file);  // UsageError naming the file
  nlohmann::json j;
  try {
    j = parse_json_input(text);
  } catch (const UsageError& e) {
    throw UsageError(file.string() + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) {
    const std::string got = j.is_array()  ? "an array"
                            : j.is_null() ? "null"
                                          : "a " + std::string(j.type_name());
    throw UsageError(file.string() + ": expected a JSON object (" + std::string(what) + "), got " +
                     got);
  }
  return j;
}

namespace json_detail {

namespace {

// 2^63 and 2^64 as doubles (exact): a double d converts to std::int64_t only if
// -2^63 <= d < 2^63, and to std::uint64_t only if 0 <= d < 2^64. The bounds themselves are
// not representable as the integers, so they are compared as doubles before any cast.
constexpr double kTwoTo63 = 9223372036854775808.0;
constexpr double kTwoTo64 = 18446744073709551616.0;

// The value as the message quotes it: its JSON text, cut short; a non-finite double (only a
// tree built in memory holds one) as "inf" or "nan", not the "null" JSON would write.
std::string quoted(const nlohmann::json& j) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) return format_double(j.get<double>());
  return excerpt(j.dump());
}

template <class I>
UsageError out_of_range(const nlohmann::json& j, std::string_view where, I lo, I hi) {
  return UsageError(std::string(where) + ": " + quoted(j) + " is out of range for an integer (" +
                    std::to_string(lo) + " .. " + std::to_string(hi) + ")");
}

// A JSON number that is not a JSON integer, refused unless it is finite and has no fraction.
void check_integral(const nlohmann::json& j, std::string_view where, double d) {
  if (!std::isfinite(d)) throw UsageError(std::string(where) + ": " + quoted(j) + " is not finite");
  if (d != std::trunc(d))
    throw UsageError(std::string(where) + ": " + quoted(j) + " is not an integer");
}

UsageError not_a(const nlohmann::json& j, std::string_view where, const char* what) {
  return UsageError(std::string(where) + ": expected " + what + ", got " + quoted(j));
}

}  // namespace

std::int64_t to_signed(const nlohmann::json& j, std::string_view where, std::int64_t lo,
                       std::int64_t hi) {
  std::int64_t v = 0;
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    if (hi < 0 || u > static_cast<std::uint64_t>(hi)) throw out_of_range(j, where, lo, hi);
    v = static_cast<std::int64_t>(u);
  } else if (j.is_number_integer()) {
    v = j.get<std::int64_t>();
  } else if (j.is_number_float()) {
    const double d = j.get<double>();
    if (std::isfinite(d) && !(d >= -kTwoTo63 && d < kTwoTo63)) throw out_of_range(j, where, lo, hi);
    check_integral(j, where, d);
    v = static_cast<std::int64_t>(d);
  } else {
    throw not_a(j, where, "an integer");
  }
  if (v < lo || v > hi) throw out_of_range(j, where, lo, hi);
  return v;
}

std::uint64_t to_unsigned(const nlohmann::json& j, std::string_view where, std::uint64_t lo,
                          std::uint64_t hi) {
  std::uint64_t v = 0;
  if (j.is_number_unsigned()) {
    v = j.get<std::uint64_t>();
  } else if (j.is_number_integer()) {
    // The parser stores a non-negative integer as unsigned; a tree built in memory may not.
    const auto i = j.get<std::int64_t>();
    if (i < 0) throw out_of_range(j, where, lo, hi);
    v = static_cast<std::uint64_t>(i);
  } else if (j.is_number_float()) {
    const double d = j.get<double>();
    if (std::isfinite(d) && !(d >= 0.0 && d < kTwoTo64)) throw out_of_range(j, where, lo, hi);
    check_integral(j, where, d);
    v = static_cast<std::uint64_t>(d);
  } else {
    throw not_a(j, where, "an integer");
  }
  if (v < lo || v > hi) throw out_of_range(j, where, lo, hi);
  return v;
}

double to_double(const nlohmann::json& j, std::string_view where) {
  if (!j.is_number()) throw not_a(j, where, "a number");
  // Any JSON integer converts (rounded to the nearest double); the parser refuses 1e999, but
  // a tree built in memory (the Python module) may hold NaN or infinity.
  const double d = j.get<double>();
  if (!std::isfinite(d)) throw UsageError(std::string(where) + ": " + quoted(j) + " is not finite");
  return d;
}

bool to_bool(const nlohmann::json& j, std::string_view where) {
  if (!j.is_boolean()) throw not_a(j, where, "true or false");
  return j.get<bool>();
}

std::string to_string(const nlohmann::json& j, std::string_view where) {
  if (!j.is_string()) throw not_a(j, where, "a string");
  return j.get<std::string>();
}

void require_array(const nlohmann::json& j, std::string_view where) {
  if (!j.is_array()) throw not_a(j, where, "an array");
}

}  // namespace json_detail

}  // namespace cac
