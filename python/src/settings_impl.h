// The template half of settings.h.
#pragma once

#include "cac/base/params.h"

namespace cac::python {

template <class P>
void apply_kwargs(P& params, const pybind11::kwargs& kwargs, std::string_view prefix) {
  std::vector<Setting> settings;
  for (const std::string& s : kwargs_as_sets(kwargs, prefix)) {
    settings.push_back(parse_assignment(s));
  }
  apply_settings(params, std::move(settings));
}

}  // namespace cac::python
