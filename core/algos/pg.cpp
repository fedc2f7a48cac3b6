// The algorithm pg: its parameters, the baseline signal and the registration.
#include "cac/core/algos/pg.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/core/actor_critic_agent.h"
#include "cac/core/algos/registry.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

void check_baseline_rate(ActorTimeRule rule, double per_step, double per_s, std::string_view prefix,
                         std::string_view step_key, std::string_view per_s_key) {
  if (rule == ActorTimeRule::PerStep) {
    require_param(std::isfinite(per_step) && per_step >= 0.0 && per_step <= 1.0, prefix, step_key,
                  "must be in [0, 1], got " + format_double(per_step));
  } else {
    require_param(std::isfinite(per_s) && per_s >= 0.0, prefix, per_s_key,
                  "must be finite and >= 0 [1/s], got " + format_double(per_s));
  }
}

double baseline_rate_at(ActorTimeRule rule, double per_step, double per_s, double dt) {
  check_control_period(dt);
  return rule == ActorTimeRule::Continuous ? -std::expm1(-dt * per_s) : per_step;
}

void PgParams::validate(std::string_view prefix) const {
  actor.validate(prefix);
  check_baseline_rate(actor.actor.time_rule, baseline_rate, baseline_rate_per_s, prefix,
                      "pg_baseline_rate", "pg_baseline_rate_per_s");
}

double PgParams::rate_per_step(double dt) const {
  return baseline_rate_at(actor.actor.time_rule, baseline_rate, baseline_rate_per_s, dt);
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
