// Where a key that a configuration lacks lives (base/params.h's refusals): the selector
// changes under which it exists, found by a search over the registered alternatives.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cac/base/params_box.h"
#include "cac/base/params_visit.h"

namespace cac {

namespace params_detail {

// The entry for `key`, or nullptr.
const KeyInfo* find_key(const std::vector<KeyInfo>& keys, std::string_view key);
// The keys a user may give (fields and selectors), for "did you mean".
std::vector<std::string> settable_keys(const std::vector<KeyInfo>& keys);

// Where a key that this configuration lacks lives: the selector values (outermost first)
// under which it exists, and what it is there.
struct Owner {
  std::vector<std::pair<std::string, std::string>> path;  // (selector, value) to switch
  std::string current;                                    // the first selector's value now
  KeyInfo info;
};
// "KEY belongs to SEL=VALUE; this run has kind=CURRENT" (or why a retired key is gone).
std::string owner_message(std::string_view shown, const Owner& owner);

// Up to two selector changes away from `params` (BFS): the first configuration that has `key`.
template <class P>
std::optional<Owner> find_owner_searched(const P& params, std::string_view key) {
  struct State {
    P cfg;
    Owner path;
  };
  std::vector<State> level;
  level.push_back({params, {}});
  constexpr int kMaxChanges = 2;
  for (int depth = 0; depth < kMaxChanges; ++depth) {
    std::vector<State> next;
    for (const State& s : level) {
      const KeyList state_keys = known_keys(s.cfg);
      for (const KeyInfo& sel : *state_keys) {
        if (sel.role != KeyRole::Selector) continue;
        bool switched = false;  // a selector is switched once on a path
        for (const auto& step : s.path.path) switched = switched || step.first == sel.key;
        if (switched) continue;
        for (const std::string& value : sel.choices) {
          if (value == sel.value) continue;
          State t = s;
          const SetRequest r{sel.key, sel.key, value, nullptr};
          if (!set_key(t.cfg, r)) continue;
          t.path.path.emplace_back(sel.key, value);
          if (t.path.path.size() == 1) t.path.current = sel.value;
          const KeyList keys = known_keys(t.cfg);
          if (const KeyInfo* k = find_key(*keys, key)) {
            t.path.info = *k;
            return t.path;
          }
          next.push_back(std::move(t));
        }
      }
    }
    level = std::move(next);
  }
  return std::nullopt;
}

// find_owner_searched, remembered per thread by the configuration's KeyShape and the key: the
// search's every state follows from the shape (equal shapes list equal keys, and a selector
// switched in equal shapes gives equal shapes), and a preset store asks it for every inherited
// key of every preset. The selectors' values alone would not do: a runtime list (the two-cue
// run's sections) changes the keys without a selector.
template <class P>
std::optional<Owner> find_owner(const P& params, std::string_view key) {
  std::string where;
  KeyShape shape{&where};
  const_cast<P&>(params).visit(shape);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
  where.push_back('\0');
  where.append(key);
  thread_local std::map<std::string, std::optional<Owner>, std::less<>> known;
  if (const auto it = known.find(where); it != known.end()) return it->second;
  constexpr std::size_t kMaxKnown = 4096;
  if (known.size() >= kMaxKnown) known.clear();
  std::optional<Owner> owner = find_owner_searched(params, key);
  known.emplace(std::move(where), owner);
  return owner;
}

}  // namespace params_detail

}  // namespace cac
