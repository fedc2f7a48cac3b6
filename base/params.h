// Generic, strict key=value access to parameter structs, for config files, --set and the
// effective configuration written next to every result.
//
// A params struct opts in with a member template listing its fields once:
//
//   struct ActorParams {
//     double noise_std = 0.05;  // [action units]
//     template <class V> void visit(V& v) {
//       v("noise_std", noise_std, "std of the node-perturbation noise [action units]");
//       v.nested("critic", critic);  // a nested params struct, keys "critic.<field>"
//     }
//   };
//
// Supported field types: double, int, std::int64_t, std::uint64_t, bool, std::string, and any
// enum with a name table (base/enum_names.h), read and written by its names.
// Every function here throws cac::UsageError naming the key and the bad value; an unknown key
// is answered with the nearest known ones ("did you mean agent.actor.noise_std?").
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/enum_names.h"
#include "base/error.h"
#include "base/excerpt.h"
#include "base/json_input.h"
#include "base/suggest.h"

namespace cac {

namespace params_detail {

template <class T>
T parse_value(std::string_view key, std::string_view text) {
  std::string s(text);  // not const: `return s` below moves it
  if constexpr (std::is_same_v<T, std::string>) {
    return s;
  } else if constexpr (NamedEnum<T>) {
    return parse_enum<T>(key, s);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (s == "true" || s == "1" || s == "on" || s == "yes") return true;
    if (s == "false" || s == "0" || s == "off" || s == "no") return false;
    throw UsageError("--set " + std::string(key) + ": '" + excerpt(s) +
                     "' is not a boolean (true|false)");
  } else if constexpr (std::is_floating_point_v<T>) {
    T v{};
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
      throw UsageError("--set " + std::string(key) + ": '" + excerpt(s) +
                       "' is not a finite number");
    }
    return v;
  } else {
    static_assert(std::is_integral_v<T>);
    T v{};
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) {
      throw UsageError("--set " + std::string(key) + ": '" + excerpt(s) + "' is not an integer");
    }
    return v;
  }
}

// A config file's value for `key`: through the checked reader of every input file
// (base/json_input.h), so an integer key refuses 1e30 and 4294967297 instead of wrapping them.
template <class T>
T from_json_value(const std::string& key, const nlohmann::json& j) {
  const std::string where = "config key " + key;
  if constexpr (NamedEnum<T>) {
    return parse_enum<T>(key, json_to<std::string>(j, where));
  } else {
    return json_to<T>(j, where);
  }
}

struct Setter {
  std::string_view key;
  std::string_view text;
  bool found = false;
  std::string prefix;
  template <class T>
  void operator()(std::string_view name, T& field, std::string_view /*doc*/) {
    if (!found && prefix + std::string(name) == key) {
      field = parse_value<T>(key, text);
      found = true;
    }
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    const std::string saved = prefix;
    prefix += std::string(name) + ".";
    q.visit(*this);
    prefix = saved;
  }
};

struct ToJson {
  nlohmann::json* out;
  template <class T>
  void operator()(std::string_view name, T& field, std::string_view /*doc*/) {
    if constexpr (NamedEnum<T>) {
      (*out)[std::string(name)] = std::string(enum_name(field));
    } else {
      (*out)[std::string(name)] = field;
    }
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    nlohmann::json sub = nlohmann::json::object();
    ToJson inner{&sub};
    q.visit(inner);
    (*out)[std::string(name)] = std::move(sub);
  }
};

// An unknown key of a config file, as the reader of a nested struct finds it; params_from_json
// rethrows it with the nearest keys of the whole struct (a key may sit under the wrong parent).
struct UnknownKey : UsageError {
  explicit UnknownKey(std::string dotted)
      : UsageError("config: unknown key '" + dotted + "'"), key(std::move(dotted)) {}
  std::string key;
};

struct FromJson {
  const nlohmann::json* in;
  std::string prefix;
  std::size_t used = 0;
  template <class T>
  void operator()(std::string_view name, T& field, std::string_view /*doc*/) {
    auto it = in->find(std::string(name));
    if (it == in->end()) return;  // missing keys keep their defaults
    field = from_json_value<T>(prefix + std::string(name), *it);
    ++used;
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    auto it = in->find(std::string(name));
    if (it == in->end()) return;
    if (!it->is_object())
      throw UsageError("config key " + prefix + std::string(name) + ": expected an object");
    FromJson inner{&*it, prefix + std::string(name) + ".", 0};
    q.visit(inner);
    if (inner.used != it->size()) inner.report_unknown(q);
    ++used;
  }
  template <class Q>
  void report_unknown(Q& q) {
    for (auto it = in->begin(); it != in->end(); ++it) {
      KeyFinder finder{it.key(), false};
      q.visit(finder);
      if (!finder.found) throw UnknownKey(prefix + it.key());
    }
  }
  struct KeyFinder {
    std::string key;
    bool found;
    template <class T>
    void operator()(std::string_view name, T&, std::string_view) {
      if (name == key) found = true;
    }
    template <class Q>
    void nested(std::string_view name, Q&) {
      if (name == key) found = true;
    }
  };
};

struct KeyLister {
  std::vector<std::pair<std::string, std::string>>* out;
  std::string prefix;
  template <class T>
  void operator()(std::string_view name, T&, std::string_view doc) {
    out->emplace_back(prefix + std::string(name), std::string(doc));
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    KeyLister inner{out, prefix + std::string(name) + "."};
    q.visit(inner);
  }
};

// Every dotted key of `params`.
template <class P>
std::vector<std::string> dotted_keys(P& params) {
  std::vector<std::pair<std::string, std::string>> keys;
  KeyLister l{&keys, ""};
  params.visit(l);
  std::vector<std::string> out;
  out.reserve(keys.size());
  for (auto& [key, doc] : keys) out.push_back(std::move(key));
  return out;
}

}  // namespace params_detail

// Sets one field from "key" and its text value. Throws UsageError for an unknown key (naming
// up to three nearest known keys) or a value that does not parse. Dotted keys reach nested
// structs ("critic.hidden_units").
template <class P>
void set_param(P& params, std::string_view key, std::string_view value) {
  params_detail::Setter s{key, value, false, ""};
  params.visit(s);
  if (!s.found) {
    throw UsageError("--set: unknown key '" + excerpt(key) + "'" +
                     did_you_mean(key, params_detail::dotted_keys(params)));
  }
}

// Applies "key=value". Throws UsageError if there is no '='.
template <class P>
void apply_setting(P& params, std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw UsageError("--set: expected KEY=VALUE, got '" + excerpt(assignment) + "'");
  }
  set_param(params, assignment.substr(0, eq), assignment.substr(eq + 1));
}

// All fields as nested JSON. (visit is non-const by design; nothing is modified.)
template <class P>
nlohmann::json params_to_json(const P& params) {
  nlohmann::json j = nlohmann::json::object();
  params_detail::ToJson t{&j};
  const_cast<P&>(params).visit(t);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  return j;
}

// Reads fields from JSON; missing keys keep their current values, unknown keys (with the
// nearest known ones) and wrong types or out-of-range numbers throw UsageError naming the key.
template <class P>
void params_from_json(P& params, const nlohmann::json& j) {
  if (!j.is_object()) throw UsageError("config: expected a JSON object");
  params_detail::FromJson f{&j, "", 0};
  try {
    params.visit(f);
    if (f.used != j.size()) f.report_unknown(params);
  } catch (const params_detail::UnknownKey& e) {
    throw UsageError("config: unknown key '" + excerpt(e.key) + "'" +
                     did_you_mean(e.key, params_detail::dotted_keys(params)));
  }
}

// (key, doc) for every field, dotted for nested structs: for --help and docs.
template <class P>
std::vector<std::pair<std::string, std::string>> param_keys(P& params) {
  std::vector<std::pair<std::string, std::string>> out;
  params_detail::KeyLister l{&out, ""};
  params.visit(l);
  return out;
}

}  // namespace cac
