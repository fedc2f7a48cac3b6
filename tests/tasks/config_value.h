// Test helper: the value of a dotted key of a configuration as its config.json holds it (null
// when the configuration has no such key), so tests read any part's keys without its type.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cac/base/params.h"

namespace cac::test {

template <class P>
nlohmann::json value_of(const P& cfg, std::string_view key) {
  std::string path(1, '/');  // (not "/" + key: GCC 12 warns -Wrestrict on that)
  path += key;
  for (char& c : path) c = c == '.' ? '/' : c;
  const nlohmann::json j = params_to_json(cfg);
  const nlohmann::json::json_pointer ptr(path);
  return j.contains(ptr) ? j.at(ptr) : nlohmann::json();
}

}  // namespace cac::test
