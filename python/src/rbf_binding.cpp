// cac._cac.RbfCode: core::RbfCode, the swing-up learners' normalized Gaussian grid, on a layout
// given per axis (centre count, range, line or circle), so any environment can feed that code.
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/core/rbf_code.h"
#include "numpy_io.h"

namespace cac::python {

namespace py = pybind11;

namespace {

// The task's minimums (tasks/cartpole/cartpole_rbf.cpp): a line spans [lo, hi] with both ends
// as centres; fewer than three centres on a circle cannot tell one direction from the other.
constexpr int kMinLineCentres = 2;
constexpr int kMinCircleCentres = 3;
// A bound against a typo in the counts: a million units is 8 MB per code and far beyond what a
// local learner on one output unit can use.
constexpr long long kMaxUnits = 1'000'000;

// One axis of the layout: a line has n centres evenly over [lo, hi], width the spacing (as the
// cart-pole's line axes: with lo = -h these are the same doubles); a circle of circumference
// hi - lo has n centres lo + k (hi - lo) / n, width the spacing (as the cart-pole's theta with
// lo = 0, hi = 2 pi: upright is a centre).
core::RbfAxis make_axis(std::size_t d, int n, double lo, double hi, bool circle) {
  const std::string where = "ranges[" + std::to_string(d) + "]";
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) {
    throw UsageError(where + ": (" + format_double(lo) + ", " + format_double(hi) +
                     ") must be finite with low < high");
  }
  const int min = circle ? kMinCircleCentres : kMinLineCentres;
  if (n < min) {
    throw UsageError(
        "centres[" + std::to_string(d) + "]: must be an integer >= " + std::to_string(min) +
        (circle ? " on a periodic axis" : " on a line axis") + ", got " + std::to_string(n));
  }
  core::RbfAxis a{"axis " + std::to_string(d), {}, 0.0, 0.0};
  if (circle) {
    a.period = hi - lo;
    a.width = a.period / n;
  } else {
    a.width = (hi - lo) / (n - 1);
  }
  for (int k = 0; k < n; ++k) a.centers.push_back(lo + k * a.width);
  return a;
}

core::RbfCode make_code(const std::vector<int>& centres,
                        const std::vector<std::pair<double, double>>& ranges,
                        const std::vector<int>& periodic) {
  if (centres.empty()) throw UsageError("centres: needs at least one axis");
  if (ranges.size() != centres.size()) {
    throw UsageError("ranges: expected " + std::to_string(centres.size()) +
                     " (low, high) pairs, one per axis, got " + std::to_string(ranges.size()));
  }
  std::set<std::size_t> circles;
  for (const int p : periodic) {
    if (p < 0 || static_cast<std::size_t>(p) >= centres.size()) {
      throw UsageError("periodic: axis " + std::to_string(p) + " is not in [0, " +
                       std::to_string(centres.size()) + ")");
    }
    circles.insert(static_cast<std::size_t>(p));
  }
  std::vector<core::RbfAxis> axes;
  long long units = 1;
  for (std::size_t d = 0; d < centres.size(); ++d) {
    axes.push_back(
        make_axis(d, centres[d], ranges[d].first, ranges[d].second, circles.contains(d)));
    units *= centres[d];
    if (units > kMaxUnits) {
      throw UsageError("centres: the grid has more than " + std::to_string(kMaxUnits) + " units");
    }
  }
  return core::RbfCode(std::move(axes));
}

}  // namespace

void bind_rbf(py::module_& m) {
  py::class_<core::RbfCode>(m, "RbfCode",
                            "The normalized Gaussian grid code of the swing-up learners "
                            "(core::RbfCode)")
      .def(py::init(&make_code), py::arg("centres"), py::arg("ranges"),
           py::arg("periodic") = std::vector<int>{})
      .def(
          "encode",
          [](const core::RbfCode& c, const py::handle& x) {
            const auto dims = static_cast<py::ssize_t>(c.dims());
            const auto units = static_cast<py::ssize_t>(c.units());
            const auto a =
                py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
            if (a && a.ndim() == 2 && a.shape(1) == dims) {  // a batch: one row per input
              py::array_t<double> out({a.shape(0), units});
              for (py::ssize_t i = 0; i < a.shape(0); ++i) {
                const std::span<const double> row(a.data(i, 0), static_cast<std::size_t>(dims));
                for (const double v : row) {
                  if (!std::isfinite(v)) {
                    throw UsageError("x: " + format_double(v) + " is not a finite number");
                  }
                }
                c.encode(row, std::span<double>(out.mutable_data(i, 0),
                                                static_cast<std::size_t>(units)));
              }
              return out;
            }
            std::vector<double> in(static_cast<std::size_t>(dims));
            read_numbers(x, in, "x");
            py::array_t<double> out(units);
            c.encode(in, std::span<double>(out.mutable_data(), static_cast<std::size_t>(units)));
            return out;
          },
          py::arg("x"))
      .def_property_readonly("dims", &core::RbfCode::dims)
      .def_property_readonly("units", &core::RbfCode::units)
      .def_property_readonly("centres",
                             [](const core::RbfCode& c) {
                               py::list out;
                               for (const auto& a : c.axes()) out.append(to_numpy(a.centers));
                               return out;
                             })
      .def_property_readonly("widths",
                             [](const core::RbfCode& c) {
                               std::vector<double> w;
                               for (const auto& a : c.axes()) w.push_back(a.width);
                               return to_numpy(w);
                             })
      .def_property_readonly("periods", [](const core::RbfCode& c) {
        std::vector<double> p;
        for (const auto& a : c.axes()) p.push_back(a.period);
        return to_numpy(p);
      });
}

}  // namespace cac::python
