// The mixed actor signal: two critics' TD errors and r - b, weighted.
#include "cac/core/algos/signal_mix.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"

namespace cac::core {

namespace {

void require_share(double v, std::string_view prefix, const char* key) {
  require_param(std::isfinite(v) && v >= 0.0 && v <= 1.0, prefix, key,
                "must be in [0, 1], got " + format_double(v));
}

}  // namespace

void SignalMixParams::validate(std::string_view prefix, ActorTimeRule rule) const {
  require_share(baseline_weight, prefix, "baseline_weight");
  require_share(slow_weight, prefix, "slow_weight");
  require_share(slow_lambda, prefix, "slow_lambda");
  require_param(std::isfinite(slow_tau_c) && slow_tau_c > 0.0, prefix, "slow_tau_c",
                "must be finite and > 0 [s], got " + format_double(slow_tau_c));
  check_baseline_rate(rule, baseline_rate, baseline_rate_per_s, prefix, "baseline_rate",
                      "baseline_rate_per_s");
}

std::uint64_t MixSignal::slow_seed(std::uint64_t seed) {
  return derive_seed(seed, {hash_tag("critic.slow")});
}

CacParams MixSignal::slow_params(const CacParams& p) {
  CacParams slow = p;
  slow.tau_c = p.mix.slow_tau_c;
  // A critic without the key (none) has nothing to bootstrap.
  const nlohmann::json lambda = p.mix.slow_lambda;
  (void)slow.critic.params().set({"bootstrap_lambda", "signal_mix.slow_lambda", "", &lambda}, "");
  return slow;
}

MixSignal::MixSignal(const CacParams& p, double dt, int obs_dim, std::uint64_t seed)
    : p_(p.mix),
      fast_(p, dt, obs_dim, seed),
      baseline_(baseline_rate_at(p.actor.actor.time_rule, p.mix.baseline_rate,
                                 p.mix.baseline_rate_per_s, dt)) {
  if (p_.slow_weight <= 0.0) return;
  try {
    slow_.emplace(slow_params(p), dt, obs_dim, slow_seed(seed));
  } catch (const UsageError& e) {  // name the keys that made the slow critic's params
    throw UsageError(std::string("signal_mix.slow_tau_c/slow_lambda: the slow critic's ") +
                     e.what());
  }
}

double MixSignal::mix(double fast, double slow, double baseline) const {
  const double td = slow_ ? (1.0 - p_.slow_weight) * fast + p_.slow_weight * slow : fast;
  return (1.0 - p_.baseline_weight) * td + p_.baseline_weight * baseline;
}

void MixSignal::begin_episode() {
  fast_.begin_episode();
  if (slow_) slow_->begin_episode();
  baseline_.begin_episode();
}

double MixSignal::step(std::span<const double> obs, double reward, bool first) {
  const double f = fast_.step(obs, reward, first);
  const double s = slow_ ? slow_->step(obs, reward, first) : 0.0;
  const double b = baseline_.step(obs, reward, first);
  return first ? 0.0 : mix(f, s, b);
}

double MixSignal::end_episode(std::span<const double> obs, double reward, EpisodeEnd end,
                              bool first) {
  const double f = fast_.end_episode(obs, reward, end, first);
  const double s = slow_ ? slow_->end_episode(obs, reward, end, first) : 0.0;
  const double b = baseline_.end_episode(obs, reward, end, first);
  return first ? 0.0 : mix(f, s, b);
}

bool MixSignal::finite() const {
  return fast_.finite() && (!slow_ || slow_->finite()) && baseline_.finite();
}

void MixSignal::save(nlohmann::json& agent) const {
  fast_.save(agent);
  baseline_.save(agent);
  if (!slow_) return;
  nlohmann::json slow;
  slow_->save(slow);
  agent["state"]["critic_slow"] = slow["state"]["critic"];
  agent["state"]["episode"]["slow_value"] = slow["state"]["episode"]["value"];
  agent["state"]["episode"]["slow_value_prev"] = slow["state"]["episode"]["value_prev"];
}

void MixSignal::restore(const nlohmann::json& state) {
  fast_.restore(state);
  baseline_.restore(state);
  if (!slow_) return;
  if (!state.contains("critic_slow")) throw UsageError("state: missing 'critic_slow'");
  try {
    slow_->restore(nlohmann::json{{"critic", state["critic_slow"]}});
  } catch (const UsageError& e) {
    throw UsageError(std::string("critic_slow: ") + e.what());
  }
}

void MixSignal::restore_episode(const nlohmann::json& episode) {
  fast_.restore_episode(episode);
  if (!slow_) return;
  if (!episode.contains("slow_value") || !episode.contains("slow_value_prev")) {
    throw UsageError("state.episode: missing 'slow_value' or 'slow_value_prev'");
  }
  slow_->restore_episode(
      {{"value", episode["slow_value"]}, {"value_prev", episode["slow_value_prev"]}});
}

}  // namespace cac::core
