// The actor code prefix: the leading observation values, checked finite.
#include "cac/core/codes/prefix_code.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/core/codes/registry.h"

namespace cac::core {

void PrefixCodeParams::validate(std::string_view prefix) const {
  if (inputs < 1) {
    throw UsageError(std::string(prefix) + "inputs: kind=prefix needs an integer >= 1, got " +
                     std::to_string(inputs));
  }
}

PrefixCode::PrefixCode(const PrefixCodeParams& p, int obs_dim) : dim_(p.inputs), obs_dim_(obs_dim) {
  p.validate();
  if (p.inputs > obs_dim) {
    throw UsageError("inputs: " + std::to_string(p.inputs) + " exceeds the observation's " +
                     std::to_string(obs_dim) + " values");
  }
}

void PrefixCode::encode(std::span<const double> obs, std::span<double> out) const {
  if (out.size() != static_cast<std::size_t>(dim_)) {
    throw std::invalid_argument("ActorCode::encode: wrong output size");
  }
  if (obs.size() != static_cast<std::size_t>(obs_dim_)) {
    throw std::invalid_argument("ActorCode::encode: wrong input size");
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(obs[i])) throw std::invalid_argument("ActorCode::encode: non-finite input");
    out[i] = obs[i];
  }
}

ActorCodePart prefix_code_part() {
  return {"prefix", "the observation's first `inputs` values; the rest reach the critic only",
          [] { return make_params_box<PrefixCodeParams>(); },
          [](const ParamsBox& p, int obs_dim) -> std::unique_ptr<ActorCode> {
            return std::make_unique<PrefixCode>(p.as<PrefixCodeParams>(), obs_dim);
          }};
}

}  // namespace cac::core
