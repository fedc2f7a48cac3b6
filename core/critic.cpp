// What every critic shares: its shape and discount checks and the kind of its saved state.
#include "cac/core/critic.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/number.h"

namespace cac::core {

Critic::Critic(std::string_view kind, const CriticSetup& setup, bool reward_units)
    : kind_(kind), n_inputs_(setup.n_inputs), gamma_(setup.gamma), reward_units_(reward_units) {
  if (setup.n_inputs < 1) {
    throw UsageError(std::string(kind) + " critic: n_inputs must be >= 1, got " +
                     std::to_string(setup.n_inputs));
  }
  if (!(std::isfinite(setup.gamma) && setup.gamma > 0.0 && setup.gamma < 1.0)) {
    throw UsageError(std::string(kind) + " critic: the discount gamma must be in (0, 1), got " +
                     format_double(setup.gamma));
  }
}

void Critic::check_inputs(std::span<const double> x) const {
  if (static_cast<int>(x.size()) != n_inputs_) {
    throw RuntimeFailure(std::string(kind_) + " critic: got " + std::to_string(x.size()) +
                         " inputs, expected " + std::to_string(n_inputs_));
  }
}

void Critic::require_kind(const nlohmann::json& j) const {
  if (!j.is_object() || j.value("kind", "") != kind_) {
    throw UsageError("critic: expected kind '" + std::string(kind_) + "'");
  }
}

nlohmann::json Critic::kind_json() const {
  return {{"kind", std::string(kind_)}, {"n_inputs", n_inputs_}};
}

}  // namespace cac::core
