// The algorithm cac: its parameters, the critic's TD error as the actor's signal, and the
// registration.
#include "cac/core/algos/cac.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/actor_critic_agent.h"
#include "cac/core/algos/registry.h"
#include "cac/core/algos/signal_mix.h"
#include "cac/core/critics/registry.h"
#include "cac/core/json_eigen.h"

namespace cac::core {

namespace {

const std::uint64_t kCriticTag = hash_tag("critic");

// gamma_c at dt, checked: for dt >> tau_c it underflows to 0, and no critic learns then.
double discount(double tau_c, double dt) {
  const double gamma = std::exp(-dt / tau_c);
  if (!(gamma > 0.0 && gamma < 1.0)) {
    throw UsageError("tau_c: the discount exp(-dt/tau_c) = " + format_double(gamma) +
                     " is not in (0, 1)");
  }
  return gamma;
}

}  // namespace

// Its critics' steps follow dt (spec §5's dt-scaled rule), where they have the rule.
CacParams::CacParams() : critic(critic_parts(), "cascade") {
  critic.set_defaults({{"step_rule", "dt-scaled"}});
}

void CacParams::validate(std::string_view prefix) const {
  actor.validate(prefix);
  if (!std::isfinite(tau_c) || tau_c <= 0.0) {
    throw UsageError(std::string(prefix) + "tau_c: must be finite and > 0 [s], got " +
                     format_double(tau_c));
  }
  critic.params().validate(std::string(prefix) + "critic.");
  mix.validate(std::string(prefix) + "signal_mix.", actor.actor.time_rule);
}

CriticSignal::CriticSignal(const CacParams& p, double dt, int obs_dim, std::uint64_t seed) {
  const CriticSetup setup{obs_dim, discount(p.tau_c, dt), dt};
  Rng critic_rng(derive_seed(seed, {kCriticTag}));
  try {
    critic_ = make_critic(p.critic, setup, critic_rng);
  } catch (const UsageError& e) {
    throw UsageError(std::string("critic.") + e.what());
  }
}

void CriticSignal::begin_episode() {
  critic_->truncate();
  v_ = 0.0;
  v_prev_ = 0.0;
}

double CriticSignal::step(std::span<const double> obs, double reward, bool first) {
  v_ = critic_->step(obs, reward);
  // At t = 0 there is no V(t-1).
  const double r_int = first ? 0.0 : critic_->td_error(reward, v_, v_prev_);
  v_prev_ = v_;
  return r_int;
}

double CriticSignal::end_episode(std::span<const double> obs, double reward, EpisodeEnd end,
                                 bool first) {
  switch (end) {
    case EpisodeEnd::Terminated:
      critic_->terminate(reward);  // learns r(T), applies the zero-reward tail, V(T) = 0
      v_ = 0.0;
      break;
    case EpisodeEnd::Truncated:
      v_ = critic_->step(obs, reward);  // learns r(T) and bootstraps on V(T) from x(T)
      critic_->truncate();
      break;
  }
  const double r_int = first ? 0.0 : critic_->td_error(reward, v_, v_prev_);
  v_prev_ = 0.0;
  return r_int;
}

bool CriticSignal::finite() const { return critic_->finite() && std::isfinite(v_); }

void CriticSignal::save(nlohmann::json& agent) const {
  agent["effective_critic"] = critic_->constants();  // for readers; not loaded
  agent["state"]["critic"] = critic_->to_json();
  agent["state"]["episode"]["value"] = v_;
  agent["state"]["episode"]["value_prev"] = v_prev_;
}

void CriticSignal::restore(const nlohmann::json& state) {
  try {
    critic_->from_json(state["critic"]);
  } catch (const UsageError& e) {
    throw UsageError(std::string("state.critic: ") + e.what());
  }
}

void CriticSignal::restore_episode(const nlohmann::json& episode) {
  v_ = number_from_json(episode, "value");
  v_prev_ = number_from_json(episode, "value_prev");
}

AlgorithmPart cac_algorithm_part() {
  return {"cac", "actor-critic: the actor learns from a critic's TD error (paper III)",
          [] { return make_params_box<CacParams>(); },
          [](const AgentConfig& cfg, const AgentShape& s) -> std::unique_ptr<Agent> {
            const CacParams& p = cfg.algo.as<CacParams>();
            std::unique_ptr<ActorSignal> signal;
            if (p.mix.enabled()) {
              signal = std::make_unique<MixSignal>(p, s.dt, s.obs_dim, s.seed);
            } else {
              signal = std::make_unique<CriticSignal>(p, s.dt, s.obs_dim, s.seed);
            }
            return std::make_unique<ActorCriticAgent>(cfg, p.actor, std::move(signal), s);
          }};
}

}  // namespace cac::core
