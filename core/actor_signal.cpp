// The actor's driving signals: a critic's TD error, or the reward minus an EWMA baseline.
#include "core/actor_signal.h"

#include <cmath>
#include <string>

#include "base/error.h"
#include "base/params.h"
#include "base/rng.h"
#include "core/coded_critic.h"
#include "core/json_eigen.h"
#include "core/mix_signal.h"

namespace cac::core {

CriticSignal::CriticSignal(const AgentConfig& cfg, double dt, int obs_dim, std::uint64_t seed)
    : params_(effective_critic_params(cfg, dt)) {
  Rng critic_rng(derive_seed(seed, {hash_tag("critic")}));
  critic_ = cfg.critic_kind == CriticKind::Coded
                ? make_coded_critic(cfg.critic_code, params_, obs_dim, critic_rng)
                : make_critic(cfg.critic_kind, params_, obs_dim, critic_rng);
}

void CriticSignal::begin_episode() {
  critic_->truncate();
  v_ = 0.0;
  v_prev_ = 0.0;
}

double CriticSignal::step(std::span<const double> obs, double reward, bool first) {
  v_ = critic_->step(obs, reward);
  const double r_int = first ? 0.0 : td_error(reward);  // at t = 0 there is no V(t-1)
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
  const double r_int = first ? 0.0 : td_error(reward);
  v_prev_ = 0.0;
  return r_int;
}

bool CriticSignal::finite() const { return critic_->finite() && std::isfinite(v_); }

void CriticSignal::save(nlohmann::json& agent) const {
  agent["effective_critic"] = params_to_json(params_);  // for readers; not loaded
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

std::unique_ptr<ActorSignal> make_actor_signal(const AgentConfig& cfg, double dt, int obs_dim,
                                               std::uint64_t seed) {
  switch (cfg.algo) {
    case Algo::Cac:
      if (cfg.signal_mix.enabled()) return std::make_unique<MixSignal>(cfg, dt, obs_dim, seed);
      return std::make_unique<CriticSignal>(cfg, dt, obs_dim, seed);
    case Algo::Pg:
      return std::make_unique<BaselineSignal>(effective_pg_baseline_rate(cfg, dt));
    case Algo::Asace:
      break;  // its own agent (core/ase_ace_agent.h), no actor signal
  }
  throw RuntimeFailure("agent: algorithm " + std::string(enum_name(cfg.algo)) +
                       " has no actor signal");
}

}  // namespace cac::core
