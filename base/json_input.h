// JSON read from an input file (a configuration, a policy, a sweep.json), parsed strictly: a
// duplicate key or absurd nesting is refused rather than half-read, and the parser's message
// quotes no raw bytes of the file; its values read by one checked conversion (json_to).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace cac {

// Levels of nested objects and arrays an input may have: the suite's deepest file (a policy)
// has five, and destroying a tree a million levels deep would overflow the stack.
inline constexpr std::size_t kMaxJsonDepth = 64;

// Parses `text`. Throws UsageError with a one-line reason (no file name: callers add theirs):
// the parser's position and error, "duplicate key 'K'", or "nested deeper than 64 levels".
nlohmann::json parse_json_input(std::string_view text);

// The JSON object in `file`, the one reader of every JSON input file (a configuration, a
// preset, a sweep.json): read whole (read_file's limits and refusals, naming the file), parsed
// by parse_json_input, required to be an object. Throws UsageError "FILE: not valid JSON:
// REASON" or "FILE: expected a JSON object (WHAT), got an array"; `what` says what the file
// should be ("a sweep configuration").
nlohmann::json read_json_object(const std::filesystem::path& file, std::string_view what);

// One checked reader for the values of every input file: a number is range-checked before it
// is converted (a cast of 4.4e123 to int is undefined behaviour, and a wrapped 1e15 is a wrong
// value read as right), and a refusal names the file and the key. `where` says both
// ("out/x/sweep.json: key trials", "config key task.substeps"); every refusal is a UsageError
// "WHERE: ...", e.g. "WHERE: 4.4e+123 is out of range for an integer (1 .. 2147483647)".
//
// T is bool, std::string, double, an integer type, or a std::vector of those (element i is
// named "WHERE[i]"). An integer takes a JSON integer or a number with no fraction (1e5); a
// double takes any finite number.
template <class T>
T json_to(const nlohmann::json& j, std::string_view where);

// An integer in [lo, hi].
template <class T>
requires(std::is_integral_v<T> && !std::is_same_v<T, bool>) T
    json_to(const nlohmann::json& j, std::string_view where, T lo, T hi);

namespace json_detail {

std::int64_t to_signed(const nlohmann::json& j, std::string_view where, std::int64_t lo,
                       std::int64_t hi);
std::uint64_t to_unsigned(const nlohmann::json& j, std::string_view where, std::uint64_t lo,
                          std::uint64_t hi);
double to_double(const nlohmann::json& j, std::string_view where);
bool to_bool(const nlohmann::json& j, std::string_view where);
std::string to_string(const nlohmann::json& j, std::string_view where);
// "WHERE: expected an array, got ..." unless `j` is an array.
void require_array(const nlohmann::json& j, std::string_view where);

template <class T>
struct IsVector : std::false_type {};
template <class U>
struct IsVector<std::vector<U>> : std::true_type {};

}  // namespace json_detail

template <class T>
requires(std::is_integral_v<T> && !std::is_same_v<T, bool>) T
    json_to(const nlohmann::json& j, std::string_view where, T lo, T hi) {
  if constexpr (std::is_signed_v<T>) {
    return static_cast<T>(json_detail::to_signed(j, where, lo, hi));
  } else {
    return static_cast<T>(json_detail::to_unsigned(j, where, lo, hi));
  }
}

template <class T>
T json_to(const nlohmann::json& j, std::string_view where) {
  if constexpr (std::is_same_v<T, bool>) {
    return json_detail::to_bool(j, where);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return json_detail::to_string(j, where);
  } else if constexpr (std::is_floating_point_v<T>) {
    static_assert(std::is_same_v<T, double>, "the suite's real numbers are doubles");
    return json_detail::to_double(j, where);
  } else if constexpr (std::is_integral_v<T>) {
    return json_to<T>(j, where, std::numeric_limits<T>::min(), std::numeric_limits<T>::max());
  } else {
    static_assert(json_detail::IsVector<T>::value, "json_to: unsupported type");
    json_detail::require_array(j, where);
    T out;
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
      out.push_back(json_to<typename T::value_type>(
          j[i], std::string(where) + "[" + std::to_string(i) + "]"));
    }
    return out;
  }
}

}  // namespace cac
