// Numbers between Python and C++ (see numpy_io.h).
#include "numpy_io.h"

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/number.h"

namespace cac::python {

namespace py = pybind11;

py::array_t<double> to_numpy(std::span<const double> values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(double));
  return out;
}

namespace {

void check_finite(std::span<const double> v, std::string_view what) {
  for (const double x : v) {
    if (!std::isfinite(x)) {
      throw UsageError(std::string(what) + ": " + format_double(x) + " is not a finite number");
    }
  }
}

std::string type_name(py::handle h) {
  return py::str(py::type::of(h).attr("__name__")).cast<std::string>();
}

// "WHAT: expected N number(s), got a TYPE".
UsageError not_numbers(std::string_view what, std::size_t n, const std::string& got) {
  return UsageError(std::string(what) + ": expected " + std::to_string(n) + " number(s), got a " +
                    got);
}

// Text and complex numbers convert to float64 (numpy parses "0.5", drops an imaginary part):
// refused before any conversion, as the CLI refuses them.
void require_real(py::handle values, std::size_t n, std::string_view what) {
  PyObject* obj = values.ptr();
  if (PyUnicode_Check(obj) || PyBytes_Check(obj) || PyComplex_Check(obj)) {
    throw not_numbers(what, n, type_name(values));
  }
  if (PyFloat_Check(obj) || PyLong_Check(obj)) return;
  py::array a;
  try {
    a = py::array::ensure(values);
  } catch (const py::error_already_set&) {
    a = {};
  }
  if (!a) {
    PyErr_Clear();
    return;  // not array-like: the conversion names it
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') {
    throw not_numbers(what, n, "sequence of " + py::str(a.dtype()).cast<std::string>());
  }
}

}  // namespace

void read_numbers(py::handle values, std::span<double> out, std::string_view what) {
  PyObject* obj = values.ptr();
  if (out.size() == 1 && PyFloat_Check(obj)) {
    out[0] = PyFloat_AS_DOUBLE(obj);
  } else if (out.size() == 1 && PyLong_Check(obj) && !PyBool_Check(obj)) {
    out[0] = PyLong_AsDouble(obj);  // an int beyond a double's range sets OverflowError
    if (PyErr_Occurred() != nullptr) {
      PyErr_Clear();
      throw UsageError(std::string(what) + ": " + excerpt(py::str(values).cast<std::string>()) +
                       " is out of range for a real number");
    }
  } else {
    // Exact float64 C-contiguous arrays are read in place; anything else converts (once).
    py::array_t<double, py::array::c_style | py::array::forcecast> a;
    if (py::array_t<double, py::array::c_style>::check_(values)) {
      a = py::reinterpret_borrow<py::array_t<double, py::array::c_style | py::array::forcecast>>(
          values);
    } else {
      require_real(values, out.size(), what);
      try {
        a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
      } catch (const py::error_already_set&) {
        a = {};
      }
      if (!a) {
        PyErr_Clear();
        throw not_numbers(what, out.size(), type_name(values));
      }
    }
    if (static_cast<std::size_t>(a.size()) != out.size()) {
      throw UsageError(std::string(what) + ": expected " + std::to_string(out.size()) +
                       " number(s), got " + std::to_string(a.size()));
    }
    std::memcpy(out.data(), a.data(), out.size() * sizeof(double));
  }
  check_finite(out, what);
}

double read_real(py::handle value, std::string_view what) {
  double v = 0.0;
  read_numbers(value, std::span<double>(&v, 1), what);
  return v;
}

long long read_int(py::handle value, std::string_view what, long long lo, long long hi) {
  if (PyBool_Check(value.ptr()) || PyIndex_Check(value.ptr()) == 0) {
    throw UsageError(std::string(what) + ": expected an integer, got a " + type_name(value));
  }
  const py::int_ n(py::reinterpret_borrow<py::object>(value));
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(n.ptr(), &overflow);
  if (PyErr_Occurred() != nullptr) {
    PyErr_Clear();
    overflow = 1;
  }
  if (overflow != 0 || v < lo || v > hi) {
    throw UsageError(std::string(what) + ": must be in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " +
                     excerpt(py::str(py::handle(n)).cast<std::string>()));
  }
  return v;
}

std::optional<std::uint64_t> read_seed(py::handle seed) {
  if (seed.is_none()) return std::nullopt;
  if (PyBool_Check(seed.ptr()) || PyIndex_Check(seed.ptr()) == 0) {
    throw UsageError("seed: expected an integer >= 0 or None, got a " + type_name(seed));
  }
  const py::int_ value(py::reinterpret_borrow<py::object>(seed));
  const unsigned long long v = PyLong_AsUnsignedLongLong(value.ptr());
  if (PyErr_Occurred() != nullptr) {
    PyErr_Clear();
    throw UsageError("seed: must be an integer in [0, 2^64), got " +
                     py::str(py::handle(value)).cast<std::string>());
  }
  return static_cast<std::uint64_t>(v);
}

std::uint64_t entropy_seed() {
  std::random_device rd;
  constexpr int kHalf = 32;
  return (static_cast<std::uint64_t>(rd()) << kHalf) ^ static_cast<std::uint64_t>(rd());
}

}  // namespace cac::python
