// Closed sets of choices as enums with one name table each. An enum opts in by declaring, in
// its own namespace (found by argument-dependent lookup):
//
//   enum class Engine { Bullet, Analytic };
//   constexpr auto enum_names(Engine) {
//     return std::array{EnumName{Engine::Bullet, "bullet"},
//                       EnumName{Engine::Analytic, "analytic"}};
//   }
//   constexpr std::string_view enum_noun(Engine) { return "engine"; }  // for messages
//
// An enum whose "unknown name" message predates its table (and must keep its text) may also
// declare  std::string enum_unknown_message(E, std::string_view what, std::string_view text);
// parse_enum then throws that message instead of the generic one.
//
// Then the params visitor reads and writes it by name (--set, JSON, --list-params), and
// parse_enum / enum_name convert anywhere else. A switch over the enum stays complete under
// -Wswitch; the name table is the only place its spellings live.
#pragma once

#include <array>
#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "cac/base/error.h"

namespace cac {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};
// Spelled out for clang 14 (scripts/lint.sh runs clang-tidy-14), which lacks C++20's class
// template argument deduction for aggregates; GCC deduces EnumName{e, "name"} without it.
template <class E>
EnumName(E, std::string_view) -> EnumName<E>;

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  enum_names(e);
  enum_noun(e);
};

// The spelling of `e`; "?" for a value outside the table (a bug, never user input).
template <NamedEnum E>
constexpr std::string_view enum_name(E e) {
  for (const auto& n : enum_names(E{})) {
    if (n.value == e) return n.name;
  }
  return "?";
}

template <NamedEnum E>
constexpr std::optional<E> enum_from_name(std::string_view name) {
  for (const auto& n : enum_names(E{})) {
    if (n.name == name) return n.value;
  }
  return std::nullopt;
}

template <class E>
concept HasOwnUnknownMessage = requires(E e, std::string_view s) {
  { enum_unknown_message(e, s, s) } -> std::convertible_to<std::string>;
};

// "a | b | c": the choices, in table order, for messages and --help.
template <NamedEnum E>
std::string enum_choices() {
  std::string out;
  for (const auto& n : enum_names(E{})) {
    if (!out.empty()) out += " | ";
    out += n.name;
  }
  return out;
}

// Parses a name; throws UsageError "WHAT: unknown NOUN 'TEXT' (expected a | b)", WHAT being the
// flag or key the text came from.
template <NamedEnum E>
E parse_enum(std::string_view what, std::string_view text) {
  if (auto e = enum_from_name<E>(text)) return *e;
  if constexpr (HasOwnUnknownMessage<E>) throw UsageError(enum_unknown_message(E{}, what, text));
  throw UsageError(std::string(what) + ": unknown " + std::string(enum_noun(E{})) + " '" +
                   std::string(text) + "' (expected " + enum_choices<E>() + ")");
}

}  // namespace cac
