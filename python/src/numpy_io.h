// Numbers between Python and C++: fresh numpy arrays out, actions and observations in (a fast
// path for contiguous float64 arrays and Python floats), seeds checked as the CLI checks them.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace cac::python {

// A new 1-D float64 array holding a copy of `values`.
pybind11::array_t<double> to_numpy(std::span<const double> values);

// Reads exactly out.size() finite real numbers from a float, an int, a sequence or an array (any
// shape with that many elements) into `out`. Throws UsageError "WHAT: ..." otherwise: for a
// string ("0.5" is text, not a number), a complex number, or an array of either.
void read_numbers(pybind11::handle values, std::span<double> out, std::string_view what);
// One finite real number (read_numbers' rules, a single value only).
double read_real(pybind11::handle value, std::string_view what);
// An integer (a Python int or a numpy integer, not a bool or a float) in [lo, hi]. Throws
// UsageError "WHAT: ..." otherwise, naming the range for one outside it.
long long read_int(pybind11::handle value, std::string_view what, long long lo, long long hi);

// None -> nullopt; an integer in [0, 2^64) -> its value. Throws UsageError "seed: ...".
std::optional<std::uint64_t> read_seed(pybind11::handle seed);

// A seed from the operating system's entropy, for an environment reset without ever a seed
// (what Gymnasium does).
std::uint64_t entropy_seed();

}  // namespace cac::python
