// Python values to `--set` text (see settings.h).
#include "settings.h"

#include <Python.h>

#include "cac/base/error.h"
#include "cac/base/number.h"

namespace cac::python {

namespace py = pybind11;

std::string setting_text(std::string_view key, py::handle value) {
  if (PyBool_Check(value.ptr())) return value.ptr() == Py_True ? "true" : "false";
  if (PyUnicode_Check(value.ptr())) return value.cast<std::string>();
  if (PyLong_Check(value.ptr())) return py::str(value).cast<std::string>();
  if (PyIndex_Check(value.ptr()) != 0) {  // numpy integers
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  }
  if (PyFloat_Check(value.ptr()) || PyObject_HasAttrString(value.ptr(), "__float__") != 0) {
    // The shortest text that reads back exactly (what Python's repr prints).
    return format_double(py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
  }
  throw UsageError("--set " + std::string(key) + ": a " +
                   std::string(py::str(py::type::of(value).attr("__name__"))) +
                   " is not a number, a boolean or a string");
}

std::string setting_key(std::string_view name) {
  std::string key;
  key.reserve(name.size());
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '_' && i + 1 < name.size() && name[i + 1] == '_') {
      key += '.';
      ++i;
    } else {
      key += name[i];
    }
  }
  return key;
}

std::vector<std::string> kwargs_as_sets(const py::kwargs& kwargs, std::string_view prefix) {
  std::vector<std::string> sets;
  for (const auto& [name, value] : kwargs) {
    const std::string key = std::string(prefix) + setting_key(py::str(name).cast<std::string>());
    sets.push_back(key + "=" + setting_text(key, value));
  }
  return sets;
}

}  // namespace cac::python
