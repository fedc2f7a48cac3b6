// The actor's local input code: a symmetric Gaussian grid and its odd part, or the
// observation's leading inputs.
#include "core/actor_code.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "base/error.h"
#include "base/number.h"

namespace cac::core {

namespace {

constexpr int kMinCentres = 2;  // both ends of +-range are centres

RbfCode grid(const ActorCodeParams& p, int obs_dim) {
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

int units(const ActorCodeParams& p, int obs_dim) {
  long long n = 1;
  for (int d = 0; d < obs_dim; ++d) {
    n *= p.centres;
    if (n > kMaxActorCodeUnits) {
      throw UsageError("actor_code.centres: " + std::to_string(p.centres) + "^" +
                       std::to_string(obs_dim) + " inputs exceed " +
                       std::to_string(kMaxActorCodeUnits));
    }
  }
  return static_cast<int>(n);
}

// The grid over +-range on every axis, after checking p and the unit count.
RbfCode checked_grid(const ActorCodeParams& p, int obs_dim) {
  p.validate("actor_code.");
  units(p, obs_dim);
  return grid(p, obs_dim);
}

}  // namespace

void ActorCodeParams::validate(std::string_view prefix) const {
  if (centres < kMinCentres) {
    throw UsageError(std::string(prefix) + "centres: must be an integer >= 2, got " +
                     std::to_string(centres));
  }
  if (!(std::isfinite(range) && range > 0.0)) {
    throw UsageError(std::string(prefix) + "range: must be finite and > 0, got " +
                     format_double(range));
  }
  if (kind == ActorCodeKind::Prefix && inputs < 1) {
    throw UsageError(std::string(prefix) + "inputs: kind=prefix needs an integer >= 1, got " +
                     std::to_string(inputs));
  }
}

ActorCode::ActorCode(const ActorCodeParams& p, int obs_dim) : kind_(p.kind), obs_dim_(obs_dim) {
  if (kind_ == ActorCodeKind::Prefix) {
    p.validate("actor_code.");
    if (p.inputs > obs_dim) {
      throw UsageError("actor_code.inputs: " + std::to_string(p.inputs) +
                       " exceeds the observation's " + std::to_string(obs_dim) + " values");
    }
    dim_ = p.inputs;
    return;
  }
  rbf_.emplace(checked_grid(p, obs_dim));
  const int n = rbf_->units();
  dim_ = kind_ == ActorCodeKind::RbfOdd ? n / 2 : n;
  if (kind_ == ActorCodeKind::RbfOdd) {
    plus_.assign(static_cast<std::size_t>(n), 0.0);
    minus_ = plus_;
    negated_.assign(static_cast<std::size_t>(obs_dim), 0.0);
  }
}

void ActorCode::encode(std::span<const double> obs, std::span<double> out) const {
  if (out.size() != static_cast<std::size_t>(dim_)) {
    throw std::invalid_argument("ActorCode::encode: wrong output size");
  }
  if (kind_ == ActorCodeKind::Prefix) {
    if (obs.size() != static_cast<std::size_t>(obs_dim_)) {
      throw std::invalid_argument("ActorCode::encode: wrong input size");
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!std::isfinite(obs[i]))
        throw std::invalid_argument("ActorCode::encode: non-finite input");
      out[i] = obs[i];
    }
    return;
  }
  if (kind_ != ActorCodeKind::RbfOdd) {
    rbf_->encode(obs, out);
    return;
  }
  if (obs.size() != negated_.size()) {
    throw std::invalid_argument("ActorCode::encode: wrong input size");
  }
  for (std::size_t d = 0; d < obs.size(); ++d) negated_[d] = -obs[d];
  rbf_->encode(obs, plus_);
  rbf_->encode(negated_, minus_);
  // f_i = b_i(x) - b_i(-x) is odd bit for bit (a - b = -(b - a) in floating point). The grid
  // is symmetric about 0, so b_i(-x) = b_{N-1-i}(x) and f_{N-1-i} = -f_i: the first half of the
  // units carries all of it.
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = plus_[i] - minus_[i];
}

std::optional<ActorCode> make_actor_code(const ActorCodeParams& p, int obs_dim) {
  if (p.kind == ActorCodeKind::None) return std::nullopt;
  return ActorCode(p, obs_dim);
}

}  // namespace cac::core
