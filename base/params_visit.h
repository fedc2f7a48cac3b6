// The visitors of base/params.h: what a params struct's visit() is walked with to set one key,
// write JSON and list the keys, choices (base/params_box.h) and rules included. The value
// parsers are here too: --set text and config-file JSON, each checked (base/json_input.h).
#pragma once

#include <charconv>
#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/base/enum_names.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/json_input.h"
#include "cac/base/params_box.h"

namespace cac {

namespace params_detail {

bool starts_with(std::string_view s, std::string_view prefix);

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

template <class T>
T request_value(const SetRequest& r) {
  return r.json ? from_json_value<T>(std::string(r.shown), *r.json)
                : parse_value<T>(r.shown, r.text);
}

// The name a choice's selector asks for.
std::string choice_value(const SetRequest& r);

// Sets the one key of a SetRequest.
struct Setter {
  const SetRequest& r;
  std::string prefix;
  bool found = false;

  bool is(std::string_view name) const {
    return !found && r.key.size() == prefix.size() + name.size() && starts_with(r.key, prefix) &&
           r.key.substr(prefix.size()) == name;
  }
  template <class T>
  void operator()(std::string_view name, T& field, std::string_view /*doc*/) {
    if (!is(name)) return;
    field = request_value<T>(r);
    found = true;
  }
  template <class E>
  void rule(std::string_view name, E& field, std::string_view doc) {
    (*this)(name, field, doc);
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    if (found) return;
    std::string inner = prefix + std::string(name) + ".";
    if (!starts_with(r.key, inner)) return;
    std::swap(prefix, inner);
    q.visit(*this);
    std::swap(prefix, inner);
  }
  void box(ParamsBox& b) {
    if (!found) found = b.set(r, prefix);
  }
  void choice(std::string_view name, Choice& c, std::string_view /*doc*/) {
    if (found) return;
    const std::string inner = prefix + std::string(name) + ".";
    if (r.key == inner + "kind") {
      c.select(choice_value(r), r.shown);
      found = true;
    } else if (starts_with(r.key, inner)) {
      found = c.params().set(r, inner);
    }
  }
  void choice_inline(std::string_view name, Choice& c, std::string_view /*doc*/) {
    if (is(name)) {
      c.select(choice_value(r), r.shown);
      found = true;
    } else if (!found) {
      found = c.params().set(r, prefix);
    }
  }
  void alias(std::string_view /*old_key*/, std::string_view /*new_key*/) {}
  void retired(std::string_view /*key*/, std::string_view /*why*/) {}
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
  template <class E>
  void rule(std::string_view name, E& field, std::string_view doc) {
    (*this)(name, field, doc);
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    nlohmann::json& sub = (*out)[std::string(name)];
    if (!sub.is_object()) sub = nlohmann::json::object();
    ToJson inner{&sub};
    q.visit(inner);
  }
  void box(ParamsBox& b) { b.to_json(*out); }
  void choice(std::string_view name, Choice& c, std::string_view /*doc*/) {
    nlohmann::json& sub = (*out)[std::string(name)];
    if (!sub.is_object()) sub = nlohmann::json::object();
    sub["kind"] = std::string(c.name());
    c.params().to_json(sub);
  }
  void choice_inline(std::string_view name, Choice& c, std::string_view /*doc*/) {
    (*out)[std::string(name)] = std::string(c.name());
    c.params().to_json(*out);
  }
  void alias(std::string_view, std::string_view) {}
  void retired(std::string_view, std::string_view) {}
};

// "doc (a | b | c)" for a selector.
std::string selector_doc(std::string_view doc, const std::vector<std::string>& choices);

// Lists the keys; a field's and a selector's doc only with `docs` (for --help and param_keys):
// the readers, which list a tree many times, need only the keys, aliases and retired keys.
struct KeyLister {
  std::vector<KeyInfo>* out;
  std::string prefix;
  bool docs = false;
  std::string doc_of(std::string_view doc) const { return docs ? std::string(doc) : std::string(); }
  std::string selector_doc_of(std::string_view doc, const std::vector<std::string>& choices) const {
    return docs ? selector_doc(doc, choices) : std::string();
  }
  template <class T>
  void operator()(std::string_view name, T&, std::string_view doc) {
    out->push_back({prefix + std::string(name), doc_of(doc), KeyRole::Field, {}, {}});
  }
  template <class E>
  void rule(std::string_view name, E& field, std::string_view doc) {
    std::vector<std::string> choices;
    for (const auto& n : enum_names(E{})) choices.emplace_back(n.name);
    std::string d = selector_doc_of(doc, choices);
    out->push_back({prefix + std::string(name), std::move(d), KeyRole::Selector, std::move(choices),
                    std::string(enum_name(field))});
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    KeyLister inner{out, prefix + std::string(name) + ".", docs};
    q.visit(inner);
  }
  void box(ParamsBox& b) { b.list(prefix, *out, docs); }
  void choice(std::string_view name, Choice& c, std::string_view doc) {
    const std::string inner = prefix + std::string(name) + ".";
    std::vector<std::string> choices = c.space().names();
    std::string d = selector_doc_of(doc, choices);
    out->push_back({inner + "kind", std::move(d), KeyRole::Selector, std::move(choices),
                    std::string(c.name())});
    c.params().list(inner, *out, docs);
  }
  void choice_inline(std::string_view name, Choice& c, std::string_view doc) {
    std::vector<std::string> choices = c.space().names();
    std::string d = selector_doc_of(doc, choices);
    out->push_back({prefix + std::string(name), std::move(d), KeyRole::Selector, std::move(choices),
                    std::string(c.name())});
    c.params().list(prefix, *out, docs);
  }
  void alias(std::string_view old_key, std::string_view new_key) {
    out->push_back(
        {prefix + std::string(old_key), prefix + std::string(new_key), KeyRole::Alias, {}, {}});
  }
  void retired(std::string_view key, std::string_view why) {
    out->push_back({prefix + std::string(key), std::string(why), KeyRole::Retired, {}, {}});
  }
};

// Every key of params; `docs` fills the docs of fields and selectors too.
template <class P>
std::vector<KeyInfo> list_keys(const P& params, bool docs = false) {
  std::vector<KeyInfo> out;
  KeyLister l{&out, "", docs};
  const_cast<P&>(params).visit(l);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  return out;
}

// What decides a configuration's list of keys, in short: every name visit() gives in order,
// where nested structs and parts open and close, and each selector's value (a choice's with the
// size of its space). Equal shapes (of one type) list equal keys, without building them: a
// struct may list keys by a rule, a choice or a runtime list (the two-cue run's sections).
struct KeyShape {
  std::string* out;
  void add(char tag, std::string_view text) {
    out->push_back(tag);
    out->append(text);
    out->push_back('\n');
  }
  template <class T>
  void operator()(std::string_view name, T& /*field*/, std::string_view /*doc*/) {
    add('f', name);
  }
  template <class E>
  void rule(std::string_view name, E& field, std::string_view /*doc*/) {
    add('r', name);
    add('=', enum_name(field));
  }
  template <class Q>
  void nested(std::string_view name, Q& q) {
    add('n', name);
    q.visit(*this);
    out->push_back('}');
  }
  void box(ParamsBox& b) {
    out->push_back('b');
    b.key_shape(*out);
    out->push_back('}');
  }
  void choice(std::string_view name, Choice& c, std::string_view /*doc*/) { part('c', name, c); }
  void choice_inline(std::string_view name, Choice& c, std::string_view /*doc*/) {
    part('i', name, c);
  }
  void alias(std::string_view old_key, std::string_view new_key) {
    add('a', old_key);
    add('>', new_key);
  }
  void retired(std::string_view key, std::string_view why) {
    add('x', key);
    add(':', why);
  }

 private:
  void part(char tag, std::string_view name, Choice& c) {
    add(tag, name);
    add('=', c.name());
    add('#', std::to_string(c.space().size()));  // a part registered later adds a choice
    c.params().key_shape(*out);
    out->push_back('}');
  }
};

using KeyList = std::shared_ptr<const std::vector<KeyInfo>>;

// list_keys(params) without the docs, remembered per thread by KeyShape: the readers list a
// tree many times (each round of apply_settings, each state of find_owner's search, each
// preset of a store), in few distinct shapes.
template <class P>
KeyList known_keys(const P& params) {
  std::string id;
  KeyShape s{&id};
  const_cast<P&>(params).visit(s);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  thread_local std::unordered_map<std::string, KeyList> known;
  if (const auto it = known.find(id); it != known.end()) return it->second;
  constexpr std::size_t kMaxKnown = 1024;
  if (known.size() >= kMaxKnown) known.clear();
  KeyList keys = std::make_shared<const std::vector<KeyInfo>>(list_keys(params));
  known.emplace(std::move(id), keys);
  return keys;
}

template <class P>
bool set_key(P& params, const SetRequest& r) {
  Setter s{r, ""};
  params.visit(s);
  return s.found;
}

}  // namespace params_detail

}  // namespace cac
