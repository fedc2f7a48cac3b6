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
//
// The configuration is a tree of variants: only the keys of what a run chose exist.
//   v.choice("critic", critic, doc)         a Choice (base/params_box.h) of registered parts:
//                                            key critic.kind picks one, its keys are critic.*
//   v.choice_inline("algo", algo, doc)      the same with the selector `algo` and the part's keys
//                                            beside it, at this level
//   v.rule("time_rule", rule, doc)          an enum that decides which of this struct's keys
//                                            exist (visit() lists them under an `if`)
//   v.box(params)                           a ParamsBox's keys at this level
//   v.alias("tau_a", "actor.tau_a")         an old name, still read
//   v.retired("critic.gamma", why)          a key that is gone, and why
// Selectors are applied before the other keys of the same batch. A key of an alternative the
// run did not choose is refused with the alternative that owns it ("agent.critic.hidden_units
// belongs to agent.critic.kind=cascade; this run has kind=linear"), or dropped where it arrives
// in bulk and had no effect (Trust::Lenient: inherited preset keys, files written by 0.2.0,
// which held every key). A file is read as 0.2.0's when it spells a key by an old name.
// Every function here throws cac::UsageError naming the key and the bad value; an unknown key
// is answered with the nearest known ones ("did you mean agent.actor.noise_std?").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/base/enum_names.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/json_input.h"
#include "cac/base/params_box.h"
#include "cac/base/params_owner.h"
#include "cac/base/params_visit.h"
#include "cac/base/suggest.h"

namespace cac {

// How the keys of a Setting that belong to no chosen alternative are treated.
enum class Trust {
  Strict,   // refused, naming the alternative that owns the key (what the user gave this run)
  Lenient,  // dropped (inherited keys, files of 0.2.0); an unknown key is still refused
  Carry,    // dropped, unknown or not (a choice carrying values to a new alternative)
  Auto,     // Lenient if the batch spells any key by an old name (a 0.2.0 file), else Strict
};

// One key and its value: --set text, or a config file's JSON value. `where` opens the messages
// ("--set", "config").
struct Setting {
  std::string key;
  std::optional<std::string> text;
  nlohmann::json json;
  Trust trust = Trust::Strict;
  std::string where = "--set";
};

namespace params_detail {

// The key an alias stands for (itself if none), and whether it was one.
std::string canonical_key(const std::vector<KeyInfo>& keys, const std::string& key, bool* alias);

[[noreturn]] void throw_unplaced(const Setting& s, const std::string& key,
                                 const std::vector<KeyInfo>& keys);

// Trust::Auto becomes Lenient when some key of the batch is an old name or a retired key
// (here or in another alternative): the batch is a 0.2.0 file, which held every key.
template <class P>
void resolve_auto_trust(const P& params, std::vector<Setting>& settings) {
  bool any_auto = false;
  for (const Setting& s : settings) any_auto = any_auto || s.trust == Trust::Auto;
  if (!any_auto) return;
  const KeyList known = known_keys(params);
  const std::vector<KeyInfo>& keys = *known;
  bool legacy = false;
  for (const Setting& s : settings) {
    if (s.trust != Trust::Auto || legacy) continue;
    const KeyInfo* k = find_key(keys, s.key);
    if (k) {
      legacy = k->role == KeyRole::Alias || k->role == KeyRole::Retired;
    } else if (const auto o = find_owner(params, s.key)) {
      legacy = o->info.role == KeyRole::Alias || o->info.role == KeyRole::Retired;
    }
  }
  for (Setting& s : settings) {
    if (s.trust == Trust::Auto) s.trust = legacy ? Trust::Lenient : Trust::Strict;
  }
}

inline SetRequest request_of(const Setting& s, const std::string& key) {
  return SetRequest{key, s.key, s.text ? std::string_view(*s.text) : std::string_view(),
                    s.text ? nullptr : &s.json};
}

}  // namespace params_detail

// Applies a batch of settings: the selectors first (outermost first, repeated while a choice
// brings new ones), then the other keys in order. Keys of an unchosen alternative follow each
// setting's Trust.
template <class P>
void apply_settings(P& params, std::vector<Setting> settings) {
  using namespace params_detail;
  if (settings.empty()) return;
  resolve_auto_trust(params, settings);
  std::vector<bool> done(settings.size(), false);
  std::vector<std::string> key(settings.size());
  KeyList known;  // the keys of params as it stands: the last round changed nothing
  while (true) {
    known = known_keys(params);
    std::vector<std::size_t> selectors;
    for (std::size_t i = 0; i < settings.size(); ++i) {
      if (done[i]) continue;
      key[i] = canonical_key(*known, settings[i].key, nullptr);
      const KeyInfo* k = find_key(*known, key[i]);
      if (k && k->role == KeyRole::Selector) selectors.push_back(i);
    }
    if (selectors.empty()) break;
    std::stable_sort(selectors.begin(), selectors.end(), [&](std::size_t a, std::size_t b) {
      return std::count(key[a].begin(), key[a].end(), '.') <
             std::count(key[b].begin(), key[b].end(), '.');
    });
    for (const std::size_t i : selectors) {
      set_key(params, request_of(settings[i], key[i]));
      done[i] = true;
    }
  }
  const std::vector<KeyInfo>& keys = *known;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    if (done[i]) continue;
    const Setting& s = settings[i];
    const KeyInfo* k = find_key(keys, key[i]);
    if (k && k->role == KeyRole::Field) {
      set_key(params, request_of(s, key[i]));
      continue;
    }
    if (s.trust == Trust::Carry) continue;
    if (k && k->role == KeyRole::Retired) {
      if (s.trust == Trust::Strict) {
        throw UsageError(s.where + ": " + excerpt(s.key) + ": no longer a key: " + k->doc);
      }
      continue;
    }
    if (const auto owner = find_owner(params, key[i])) {
      if (s.trust == Trust::Strict) throw UsageError(s.where + ": " + owner_message(s.key, *owner));
      continue;
    }
    throw_unplaced(s, key[i], keys);
  }
}

// Whether `key` (an old name read as today's) is a field or selector of params as it stands.
template <class P>
bool has_key(const P& params, const std::string& key) {
  const params_detail::KeyList known = params_detail::known_keys(params);
  const std::vector<KeyInfo>& keys = *known;
  const KeyInfo* k =
      params_detail::find_key(keys, params_detail::canonical_key(keys, key, nullptr));
  return k != nullptr && (k->role == KeyRole::Field || k->role == KeyRole::Selector);
}

// Why `key` is no key of params: "KEY belongs to SEL=VALUE; this run has ...", why a retired
// key is gone, or "unknown key 'KEY'".
template <class P>
std::string missing_key_reason(const P& params, const std::string& key) {
  const params_detail::KeyList known = params_detail::known_keys(params);
  const std::vector<KeyInfo>& keys = *known;
  const std::string canonical = params_detail::canonical_key(keys, key, nullptr);
  if (const KeyInfo* k = params_detail::find_key(keys, canonical);
      k != nullptr && k->role == KeyRole::Retired) {
    return excerpt(key) + ": no longer a key: " + k->doc;
  }
  if (const auto owner = params_detail::find_owner(params, canonical)) {
    return params_detail::owner_message(key, *owner);
  }
  return "unknown key '" + excerpt(key) + "'";
}

// Sets one field from "key" and its text value. Throws UsageError for an unknown key (naming
// up to three nearest known keys), a key of an alternative this configuration did not choose,
// or a value that does not parse. Dotted keys reach nested structs ("critic.hidden_units").
template <class P>
void set_param(P& params, std::string_view key, std::string_view value) {
  apply_settings(params, {Setting{std::string(key), std::string(value), {}, Trust::Strict}});
}

// "key=value" as a Setting; throws UsageError if there is no '='.
Setting parse_assignment(std::string_view assignment, Trust trust = Trust::Strict);

// Applies "key=value". Throws UsageError if there is no '='.
template <class P>
void apply_setting(P& params, std::string_view assignment) {
  apply_settings(params, {parse_assignment(assignment)});
}

// All fields as nested JSON. (visit is non-const by design; nothing is modified.)
template <class P>
nlohmann::json params_to_json(const P& params) {
  nlohmann::json j = nlohmann::json::object();
  params_detail::ToJson t{&j};
  const_cast<P&>(params).visit(t);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  return j;
}

namespace params_detail {
// Dotted keys and their values of a nested JSON object; a member stays whole where `keys`
// names it (so a wrong type is reported on the key), else an object is entered.
void flatten_json(const nlohmann::json& j, const std::string& prefix,
                  const std::vector<KeyInfo>& keys, Trust trust, const std::string& where,
                  std::vector<Setting>& out);
}  // namespace params_detail

// The settings of a nested JSON object (a config file) for apply_settings.
template <class P>
std::vector<Setting> settings_from_json(const P& params, const nlohmann::json& j, Trust trust,
                                        const std::string& where = "config") {
  if (!j.is_object()) throw UsageError(where + ": expected a JSON object");
  std::vector<Setting> out;
  params_detail::flatten_json(j, "", *params_detail::known_keys(params), trust, where, out);
  return out;
}

// The same for an object whose members each carry their own Trust: trust_of(member name).
template <class P, class TrustOf>
std::vector<Setting> settings_from_json_each(const P& params, const nlohmann::json& j,
                                             TrustOf trust_of,
                                             const std::string& where = "config") {
  std::vector<Setting> out;
  if (j.empty()) return out;
  const params_detail::KeyList keys = params_detail::known_keys(params);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const nlohmann::json one = {{it.key(), *it}};
    params_detail::flatten_json(one, "", *keys, trust_of(it.key()), where, out);
  }
  return out;
}

// Reads fields from JSON; missing keys keep their current values, unknown keys (with the
// nearest known ones) and wrong types or out-of-range numbers throw UsageError naming the key.
// Trust::Auto reads a 0.2.0 file (one that spells an old key name) leniently.
template <class P>
void params_from_json(P& params, const nlohmann::json& j, Trust trust = Trust::Auto) {
  apply_settings(params, settings_from_json(params, j, trust));
}

// Whether JSON `j` for `params` is in 0.2.0's layout (it spells a key by an old name): then a
// part of it read alone (a config.json's task tree) is read with Trust::Lenient too.
template <class P>
bool legacy_layout(const P& params, const nlohmann::json& j) {
  std::vector<Setting> s = settings_from_json(params, j, Trust::Auto);
  params_detail::resolve_auto_trust(params, s);
  return !s.empty() && s.front().trust == Trust::Lenient;
}

// (key, doc) for every field and selector, dotted for nested structs: for --help and docs.
template <class P>
std::vector<std::pair<std::string, std::string>> param_keys(const P& params) {
  std::vector<std::pair<std::string, std::string>> out;
  for (KeyInfo& k : params_detail::list_keys(params, /*docs=*/true)) {
    if (k.role == KeyRole::Field || k.role == KeyRole::Selector)
      out.emplace_back(std::move(k.key), std::move(k.doc));
  }
  return out;
}

// A params struct behind the ParamsBox interface (base/params_box.h). P has visit() and
// validate(std::string_view prefix); instantiate it where P's part is registered.
template <class P>
class Boxed final : public ParamsBox {
 public:
  Boxed() = default;
  explicit Boxed(P p) : value_(std::move(p)) {}

  std::unique_ptr<ParamsBox> clone() const override { return std::make_unique<Boxed>(*this); }
  bool set(const SetRequest& r, const std::string& prefix) override {
    params_detail::Setter s{r, prefix};
    value_.visit(s);
    return s.found;
  }
  void to_json(nlohmann::json& out) const override {
    params_detail::ToJson t{&out};
    const_cast<P&>(value_).visit(t);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  }
  void list(const std::string& prefix, std::vector<KeyInfo>& out, bool docs) const override {
    params_detail::KeyLister l{&out, prefix, docs};
    const_cast<P&>(value_).visit(l);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  }
  void key_shape(std::string& out) const override {
    params_detail::KeyShape s{&out};
    const_cast<P&>(value_).visit(s);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  }
  void validate(std::string_view prefix) const override { value_.validate(prefix); }
  void carry_from(const ParamsBox& from) override {
    nlohmann::json j = nlohmann::json::object();
    from.to_json(j);
    Root root{this};
    apply_settings(root, settings_from_json(root, j, Trust::Carry, "carry"));
  }
  const void* data(const std::type_info& t) const override {
    return t == typeid(P) ? &value_ : nullptr;
  }

 private:
  struct Root {
    ParamsBox* box;
    template <class V>
    void visit(V& v) {
      v.box(*box);
    }
  };
  P value_;
};

template <class P>
std::unique_ptr<ParamsBox> make_params_box(P p = P{}) {
  return std::make_unique<Boxed<P>>(std::move(p));
}

// Throws UsageError "<prefix><field>: <why>" unless ok: the check of a params struct's validate().
inline void require_param(bool ok, std::string_view prefix, std::string_view field,
                          const std::string& why) {
  if (!ok) throw UsageError(std::string(prefix) + std::string(field) + ": " + why);
}

// A part without parameters.
struct NoParams {
  template <class V>
  void visit(V& /*v*/) {}
  void validate(std::string_view /*prefix*/) const {}
};

}  // namespace cac
