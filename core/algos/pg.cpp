// The algorithm pg: its parameters, the baseline signal and the registration.
#include "core/algos/pg.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/number.h"
#include "base/params.h"
#include "core/actor_critic_agent.h"
#include "core/algos/registry.h"
#include "core/json_eigen.h"

namespace cac::core {

void PgParams::validate(std::string_view prefix) const {
  actor.validate(prefix);
  const std::string p(prefix);
  if (actor.actor.time_rule == ActorTimeRule::PerStep) {
    if (!std::isfinite(baseline_rate) || baseline_rate < 0.0 || baseline_rate > 1.0) {
      throw UsageError(p + "pg_baseline_rate: must be in [0, 1], got " +
                       format_double(baseline_rate));
    }
  } else if (!std::isfinite(baseline_rate_per_s) || baseline_rate_per_s < 0.0) {
    throw UsageError(p + "pg_baseline_rate_per_s: must be finite and >= 0 [1/s], got " +
                     format_double(baseline_rate_per_s));
  }
}

double PgParams::rate_per_step(double dt) const {
  check_control_period(dt);
  switch (actor.actor.time_rule) {
    case ActorTimeRule::PerStep:
      return baseline_rate;
    case ActorTimeRule::Continuous:
      return -std::expm1(-dt * baseline_rate_per_s);
  }
  return baseline_rate;
}

double BaselineSignal::step(std::span<const double> /*obs*/, double reward, bool first) {
  if (first) return 0.0;  // r(0) is no reward, only the protocol's placeholder: skip it
  const double r_int = reward - baseline_;
  baseline_ += rate_ * (reward - baseline_);
  return r_int;
}

bool BaselineSignal::finite() const { return std::isfinite(baseline_); }

void BaselineSignal::save(nlohmann::json& agent) const { agent["state"]["baseline"] = baseline_; }

void BaselineSignal::restore(const nlohmann::json& state) {
  try {
    baseline_ = number_from_json(state, "baseline");
  } catch (const UsageError& e) {
    throw UsageError(std::string("state: ") + e.what());
  }
}

AlgorithmPart pg_algorithm_part() {
  return {"pg", "direct policy gradient: the actor learns from r - b, an EWMA baseline; no critic",
          [] { return make_params_box<PgParams>(); },
          [](const AgentConfig& cfg, const AgentShape& s) -> std::unique_ptr<Agent> {
            const PgParams& p = cfg.algo.as<PgParams>();
            return std::make_unique<ActorCriticAgent>(
                cfg, p.actor, std::make_unique<BaselineSignal>(p.rate_per_step(s.dt)), s);
          }};
}

}  // namespace cac::core
