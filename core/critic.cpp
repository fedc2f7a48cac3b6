// The critic factory and the null critic (V == 0).
#include "core/critic.h"

#include <string>

#include "base/error.h"
#include "core/cascade_critic.h"
#include "core/linear_critic.h"

namespace cac::core {

Critic::Critic(CriticKind kind, int n_inputs) : kind_(kind), n_inputs_(n_inputs) {
  if (n_inputs < 1) {
    throw UsageError(std::string(enum_name(kind)) + " critic: n_inputs must be >= 1, got " +
                     std::to_string(n_inputs));
  }
}

void Critic::check_inputs(std::span<const double> x) const {
  if (static_cast<int>(x.size()) != n_inputs_) {
    throw RuntimeFailure(std::string(enum_name(kind_)) + " critic: got " +
                         std::to_string(x.size()) + " inputs, expected " +
                         std::to_string(n_inputs_));
  }
}

void Critic::require_kind(const nlohmann::json& j) const {
  const std::string_view name = enum_name(kind_);
  if (!j.is_object() || j.value("kind", "") != name) {
    throw UsageError("critic: expected kind '" + std::string(name) + "'");
  }
}

double NullCritic::step(std::span<const double> x, double /*reward*/) {
  check_inputs(x);
  return 0.0;
}

std::unique_ptr<Critic> make_critic(CriticKind kind, const CascadeCriticParams& params,
                                    int n_inputs, Rng& rng) {
  switch (kind) {
    case CriticKind::Cascade:
      return std::make_unique<CascadeCritic>(params, n_inputs, rng);
    case CriticKind::Linear:
      return std::make_unique<LinearCritic>(params, n_inputs);
    case CriticKind::None:
      return std::make_unique<NullCritic>(n_inputs);
    case CriticKind::Coded:
      break;  // needs its code's params: make_coded_critic (core/coded_critic.h)
  }
  throw RuntimeFailure("critic: kind " + std::string(enum_name(kind)) + " is not made here");
}

}  // namespace cac::core
