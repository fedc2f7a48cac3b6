// The algorithm pg: direct policy gradient, the actor-critic agent's actor driven by the
// reward minus an EWMA baseline, r(t) - b; no critic.
#pragma once

#include <span>
#include <string_view>

#include "cac/core/actor_setup.h"
#include "cac/core/actor_signal.h"

namespace cac::core {

struct PgParams {
  ActorSetup actor;
  // The baseline's rate, in the unit of the actor's time rule: beta per step (per-step rule),
  // or per second (continuous rule: beta = 1 - exp(-dt*rate)). 0 = no baseline.
  double baseline_rate = 1e-3;       // [per step]
  double baseline_rate_per_s = 0.1;  // [1/s]

  // Throws cac::UsageError naming prefix + the first bad key.
  void validate(std::string_view prefix = "") const;
  // beta per step at dt [s].
  double rate_per_step(double dt) const;

  template <class V>
  void visit(V& v) {
    actor.visit(v);
    if (actor.actor.time_rule == ActorTimeRule::PerStep) {
      v("pg_baseline_rate", baseline_rate,
        "rate beta of the EWMA reward baseline, 0 = no baseline [per step]");
    } else {
      v("pg_baseline_rate_per_s", baseline_rate_per_s,
        "baseline rate, beta = 1 - exp(-dt*rate), 0 = no baseline [1/s]");
    }
  }
};

// The EWMA baseline's beta per step at dt [s]: per_step under the per-step actor rule, else
// 1 - exp(-dt*per_s).
double baseline_rate_at(ActorTimeRule rule, double per_step, double per_s, double dt);
// Throws cac::UsageError "<prefix><step_key>: ..." (per-step rule) or "<prefix><per_s_key>: ..."
// for a rate outside its range.
void check_baseline_rate(ActorTimeRule rule, double per_step, double per_s, std::string_view prefix,
                         std::string_view step_key, std::string_view per_s_key);

// r_int = r - b with b before it sees r (so it never contains the current reward), then
// b <- b + beta (r - b). Carried across episodes; beta = 0 leaves b = 0, r_int = r.
class BaselineSignal final : public ActorSignal {
 public:
  explicit BaselineSignal(double rate) : rate_(rate) {}

  void begin_episode() override {}
  double step(std::span<const double> obs, double reward, bool first) override;
  // Without a critic there is nothing to bootstrap: terminal and time-out differ only in the
  // task's reward.
  double end_episode(std::span<const double> obs, double reward, EpisodeEnd /*end*/,
                     bool first) override {
    return step(obs, reward, first);
  }
  double value() const override { return 0.0; }
  bool finite() const override;
  void save(nlohmann::json& agent) const override;
  std::string_view required_state() const override { return ""; }
  void restore(const nlohmann::json& state) override;
  void restore_episode(const nlohmann::json& /*episode*/) override {}

  double baseline() const { return baseline_; }

 private:
  double rate_;
  double baseline_ = 0.0;
};

}  // namespace cac::core
