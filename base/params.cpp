// The parts of base/params.h that need no params type: key lists, messages, JSON flattening.
#include "cac/base/params.h"

namespace cac {

namespace params_detail {

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

std::string choice_value(const SetRequest& r) {
  if (r.json) return json_to<std::string>(*r.json, "config key " + std::string(r.shown));
  return std::string(r.text);
}

std::string selector_doc(std::string_view doc, const std::vector<std::string>& choices) {
  std::string out(doc);
  out += out.empty() ? "" : ": ";
  for (std::size_t i = 0; i < choices.size(); ++i) out += (i > 0 ? " | " : "") + choices[i];
  return out;
}

const KeyInfo* find_key(const std::vector<KeyInfo>& keys, std::string_view key) {
  for (const KeyInfo& k : keys) {
    if (k.key == key) return &k;
  }
  return nullptr;
}

std::vector<std::string> settable_keys(const std::vector<KeyInfo>& keys) {
  std::vector<std::string> out;
  for (const KeyInfo& k : keys) {
    if (k.role == KeyRole::Field || k.role == KeyRole::Selector) out.push_back(k.key);
  }
  return out;
}

namespace {

std::string last_part(std::string_view key) {
  const auto dot = key.rfind('.');
  return std::string(dot == std::string_view::npos ? key : key.substr(dot + 1));
}

bool is_prefix_of_a_key(const std::vector<KeyInfo>& keys, const std::string& key) {
  const std::string inner = key + ".";
  for (const KeyInfo& k : keys) {
    if (starts_with(k.key, inner)) return true;
  }
  return false;
}

}  // namespace

std::string owner_message(std::string_view shown, const Owner& owner) {
  if (owner.info.role == KeyRole::Retired) {
    return excerpt(shown) + ": no longer a key: " + owner.info.doc;
  }
  std::string out = excerpt(shown) + " belongs to ";
  for (std::size_t i = 0; i < owner.path.size(); ++i) {
    out += (i > 0 ? ", " : "") + owner.path[i].first + "=" + owner.path[i].second;
  }
  if (!owner.path.empty()) {
    out += "; this run has " + last_part(owner.path.front().first) + "=" + owner.current;
  }
  return out;
}

std::string canonical_key(const std::vector<KeyInfo>& keys, const std::string& key, bool* alias) {
  const KeyInfo* k = find_key(keys, key);
  const bool is_alias = k != nullptr && k->role == KeyRole::Alias;
  if (alias) *alias = is_alias;
  return is_alias ? k->doc : key;
}

void throw_unplaced(const Setting& s, const std::string& key, const std::vector<KeyInfo>& keys) {
  if (!s.text && is_prefix_of_a_key(keys, key)) {
    throw UsageError(s.where + " key " + excerpt(s.key) + ": expected an object");
  }
  throw UsageError(s.where + ": unknown key '" + excerpt(s.key) + "'" +
                   did_you_mean(s.key, settable_keys(keys)));
}

void flatten_json(const nlohmann::json& j, const std::string& prefix,
                  const std::vector<KeyInfo>& keys, Trust trust, const std::string& where,
                  std::vector<Setting>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix + it.key();
    if (find_key(keys, key) != nullptr || !it->is_object()) {
      out.push_back(Setting{key, std::nullopt, *it, trust, where});
    } else {
      flatten_json(*it, key + ".", keys, trust, where, out);
    }
  }
}

}  // namespace params_detail

Setting parse_assignment(std::string_view assignment, Trust trust) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw UsageError("--set: expected KEY=VALUE, got '" + excerpt(assignment) + "'");
  }
  return Setting{
      std::string(assignment.substr(0, eq)), std::string(assignment.substr(eq + 1)), {}, trust};
}

}  // namespace cac
