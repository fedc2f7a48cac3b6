// The box code: interval search per axis and the mixed-radix box number.
#include "cac/core/box_code.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cac/base/error.h"

namespace cac::core {

namespace {

void check_axis(const BoxAxis& a) {
  if (a.edges.size() < 2) throw UsageError("box axis '" + a.name + "': needs at least 2 edges");
  for (std::size_t k = 0; k < a.edges.size(); ++k) {
    if (std::isnan(a.edges[k])) throw UsageError("box axis '" + a.name + "': edge is NaN");
    if (k > 0 && !(a.edges[k - 1] < a.edges[k])) {
      throw UsageError("box axis '" + a.name + "': edges must be strictly increasing");
    }
  }
}

// Interval index of v on axis a, or -1 outside [e_0, e_n] (or NaN).
int interval(const BoxAxis& a, double v) {
  const auto& e = a.edges;
  if (!(v >= e.front() && v <= e.back())) return -1;
  if (v == e.back()) return static_cast<int>(e.size()) - 2;  // last interval is closed
  const auto it = std::upper_bound(e.begin(), e.end(), v);
  return static_cast<int>(it - e.begin()) - 1;
}

}  // namespace

BoxCode::BoxCode(std::vector<BoxAxis> axes) : axes_(std::move(axes)) {
  if (axes_.empty()) throw UsageError("box code: needs at least one axis");
  for (const auto& a : axes_) {
    check_axis(a);
    boxes_ *= static_cast<int>(a.edges.size()) - 1;
  }
}

std::optional<int> BoxCode::box(std::span<const double> input) const {
  if (input.size() != axes_.size()) throw std::invalid_argument("box code: wrong input size");
  int index = 0;
  int stride = 1;
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    const int k = interval(axes_[d], input[d]);
    if (k < 0) return std::nullopt;
    index += k * stride;
    stride *= static_cast<int>(axes_[d].edges.size()) - 1;
  }
  return index;
}

void BoxCode::encode(std::span<const double> input, std::span<double> out) const {
  if (static_cast<int>(out.size()) != boxes_) {
    throw std::invalid_argument("box code: wrong output size");
  }
  std::fill(out.begin(), out.end(), 0.0);
  if (const auto b = box(input)) out[static_cast<std::size_t>(*b)] = 1.0;
}

}  // namespace cac::core
