// The actor's Gaussian grid code and its odd part (registered as rbf and rbf-odd).
#include "cac/core/codes/grid_code.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/codes/registry.h"

namespace cac::core {

namespace {

constexpr int kMinCentres = 2;  // both ends of +-range are centres

int units(const GridCodeParams& p, int obs_dim) {
  long long n = 1;
  for (int d = 0; d < obs_dim; ++d) {
    n *= p.centres;
    if (n > kMaxActorCodeUnits) {
      throw UsageError("centres: " + std::to_string(p.centres) + "^" + std::to_string(obs_dim) +
                       " inputs exceed " + std::to_string(kMaxActorCodeUnits));
    }
  }
  return static_cast<int>(n);
}

// The grid over +-range on every axis, after checking p and the unit count.
RbfCode grid(const GridCodeParams& p, int obs_dim) {
  p.validate();
  units(p, obs_dim);
  const double spacing = 2.0 * p.range / (p.centres - 1);
  std::vector<RbfAxis> axes;
  for (int d = 0; d < obs_dim; ++d) {
    RbfAxis a{"observation " + std::to_string(d), {}, spacing, 0.0};
    // (k - (n-1)/2) spacing: centre n-1-k is exactly the negative of centre k.
    const double mid = 0.5 * (p.centres - 1);
    for (int k = 0; k < p.centres; ++k) a.centers.push_back((k - mid) * spacing);
    axes.push_back(std::move(a));
  }
  return RbfCode(std::move(axes));
}

std::unique_ptr<ActorCode> make_grid(const ParamsBox& params, int obs_dim, bool odd) {
  return std::make_unique<GridCode>(params.as<GridCodeParams>(), obs_dim, odd);
}

}  // namespace

void GridCodeParams::validate(std::string_view prefix) const {
  if (centres < kMinCentres) {
    throw UsageError(std::string(prefix) + "centres: must be an integer >= 2, got " +
                     std::to_string(centres));
  }
  if (!(std::isfinite(range) && range > 0.0)) {
    throw UsageError(std::string(prefix) + "range: must be finite and > 0, got " +
                     format_double(range));
  }
}

GridCode::GridCode(const GridCodeParams& p, int obs_dim, bool odd)
    : rbf_(grid(p, obs_dim)), odd_(odd), dim_(odd ? rbf_.units() / 2 : rbf_.units()) {
  if (odd_) {
    plus_.assign(static_cast<std::size_t>(rbf_.units()), 0.0);
    minus_ = plus_;
    negated_.assign(static_cast<std::size_t>(obs_dim), 0.0);
  }
}

void GridCode::encode(std::span<const double> obs, std::span<double> out) const {
  if (out.size() != static_cast<std::size_t>(dim_)) {
    throw std::invalid_argument("ActorCode::encode: wrong output size");
  }
  if (!odd_) {
    rbf_.encode(obs, out);
    return;
  }
  if (obs.size() != negated_.size()) {
    throw std::invalid_argument("ActorCode::encode: wrong input size");
  }
  for (std::size_t d = 0; d < obs.size(); ++d) negated_[d] = -obs[d];
  rbf_.encode(obs, plus_);
  rbf_.encode(negated_, minus_);
  // f_i = b_i(x) - b_i(-x) is odd bit for bit (a - b = -(b - a) in floating point). The grid
  // is symmetric about 0, so b_i(-x) = b_{N-1-i}(x) and f_{N-1-i} = -f_i: the first half of the
  // units carries all of it.
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = plus_[i] - minus_[i];
}

ActorCodePart rbf_code_part() {
  return {"rbf", "a normalized Gaussian grid b(x) over the observation (it sums to 1)",
          [] { return make_params_box<GridCodeParams>(); },
          [](const ParamsBox& p, int obs_dim) { return make_grid(p, obs_dim, false); }};
}

ActorCodePart rbf_odd_code_part() {
  return {"rbf-odd", "the grid made odd, b(x) - b(-x): every policy keeps pi(-x) = -pi(x)",
          [] { return make_params_box<GridCodeParams>(); },
          [](const ParamsBox& p, int obs_dim) { return make_grid(p, obs_dim, true); }};
}

}  // namespace cac::core
