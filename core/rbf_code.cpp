// The normalized Gaussian grid code: per-axis normalized Gaussians and their outer product.
#include "cac/core/rbf_code.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cac/base/error.h"

namespace cac::core {

namespace {

void check_axis(const RbfAxis& a) {
  const std::string where = "rbf axis '" + a.name + "': ";
  if (a.centers.empty()) throw UsageError(where + "needs at least one centre");
  for (double c : a.centers) {
    if (!std::isfinite(c)) throw UsageError(where + "centre is not finite");
  }
  if (!(std::isfinite(a.width) && a.width > 0.0)) throw UsageError(where + "width must be > 0");
  if (!(std::isfinite(a.period) && a.period >= 0.0)) {
    throw UsageError(where + "period must be finite and >= 0");
  }
}

// Signed distance from c to v, wrapped into [-period/2, period/2] on a circular axis.
double distance(const RbfAxis& a, double v, double c) {
  const double d = v - c;
  return a.period > 0.0 ? std::remainder(d, a.period) : d;
}

// The axis's normalized activations into g. Exponents are shifted by the nearest centre's, so
// the largest term is exp(0) = 1 and the sum never underflows to zero.
void axis_code(const RbfAxis& a, double v, std::span<double> g) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < a.centers.size(); ++k) {
    g[k] = distance(a, v, a.centers[k]);
    nearest = std::min(nearest, g[k] * g[k]);
  }
  const double inv_two_var = 0.5 / (a.width * a.width);
  double sum = 0.0;
  for (std::size_t k = 0; k < a.centers.size(); ++k) {
    g[k] = std::exp(-(g[k] * g[k] - nearest) * inv_two_var);
    sum += g[k];
  }
  for (std::size_t k = 0; k < a.centers.size(); ++k) g[k] /= sum;
}

}  // namespace

RbfCode::RbfCode(std::vector<RbfAxis> axes) : axes_(std::move(axes)) {
  if (axes_.empty()) throw UsageError("rbf code: needs at least one axis");
  std::size_t largest = 0;
  for (const auto& a : axes_) {
    check_axis(a);
    units_ *= static_cast<int>(a.centers.size());
    largest = std::max(largest, a.centers.size());
  }
  axis_code_.assign(largest, 0.0);
}

void RbfCode::encode(std::span<const double> input, std::span<double> out) const {
  if (input.size() != axes_.size() || out.size() != static_cast<std::size_t>(units_)) {
    throw std::invalid_argument("RbfCode::encode: wrong input or output size");
  }
  out[0] = 1.0;
  std::size_t filled = 1;  // the code of the axes so far occupies out[0, filled)
  for (std::size_t d = 0; d < axes_.size(); ++d) {
    if (!std::isfinite(input[d])) {
      throw std::invalid_argument("RbfCode::encode: non-finite input on axis " + axes_[d].name);
    }
    const std::size_t n = axes_[d].centers.size();
    const std::span<double> g(axis_code_.data(), n);
    axis_code(axes_[d], input[d], g);
    // Block j of the new code is the old code times g_j; the blocks are written from the last
    // down, so block 0 (in place) is the last to read the old code.
    for (std::size_t j = n; j-- > 0;) {
      for (std::size_t k = 0; k < filled; ++k) out[k + filled * j] = out[k] * g[j];
    }
    filled *= n;
  }
}

}  // namespace cac::core
