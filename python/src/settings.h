// Python keyword arguments as `--set` settings: the same keys, the same parsing and the same
// error messages as the CLI (base/params.h), so a bad key raises the CLI's line as ValueError.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <pybind11/pybind11.h>

namespace cac::python {

// The text `--set` would receive for a Python value: str as is, bool as true/false, int in
// decimal, float in the shortest form that reads back exactly. Throws UsageError for other
// types, naming the key.
std::string setting_text(std::string_view key, pybind11::handle value);

// The key of a keyword argument: "actor__noise_std" (a Python identifier) reads as
// "actor.noise_std"; keys with dots (from a dict: **{"actor.noise_std": 0.1}) stay as they are.
std::string setting_key(std::string_view name);

// Applies every keyword of `kwargs` to `params` as `--set PREFIX<key>=<value>` (prefix "task.",
// "agent." or "" for full keys).
template <class P>
void apply_kwargs(P& params, const pybind11::kwargs& kwargs, std::string_view prefix);

// The keyword arguments as `--set PREFIX<key>=<value>` lines, in order (for the run resolver).
std::vector<std::string> kwargs_as_sets(const pybind11::kwargs& kwargs, std::string_view prefix);

}  // namespace cac::python

#include "settings_impl.h"
