// The algorithm cac: the actor-critic agent's actor driven by a critic's TD error (spec §4,
// paper eq. 10), the critic any registered one (core/critics/registry.h) at the discount
// gamma_c = exp(-dt/tau_c).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "cac/base/params_box.h"
#include "cac/core/actor_setup.h"
#include "cac/core/actor_signal.h"
#include "cac/core/algos/signal_mix_params.h"
#include "cac/core/critic.h"

namespace cac::core {

struct CacParams {
  CacParams();  // the cascade critic

  ActorSetup actor;
  double tau_c = 0.5;   // [s] critic time constant: gamma_c = exp(-dt/tau_c)
  Choice critic;        // of core/critics/registry.h
  SignalMixParams mix;  // r - b and a slow critic mixed into the TD error (off by default)

  // Throws cac::UsageError naming prefix + the first bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v.alias("critic_kind", "critic.kind");  // 0.2.0's names
    v.alias("critic_step_rule", "critic.step_rule");
    v.alias("critic_step_coef", "critic.step_coef");
    v.alias("critic_step_dt_ref", "critic.step_dt_ref");
    v.alias("critic_readout_step_ratio", "critic.readout_step_ratio");
    v.alias("critic_code.inner", "critic.inner");  // the coded critic's first names (issue 31)
    v.alias("critic_code.layout", "critic.layout");
    v.alias("critic_code.centres", "critic.centres");
    v.alias("critic_code.range", "critic.range");
    v.alias("critic_code.step_gain", "critic.step_gain");
    v.retired("critic.gamma", "the critic's discount is exp(-dt/tau_c): set agent.tau_c [s]");
    actor.visit(v);
    v("tau_c", tau_c, "critic time constant, gamma_c = exp(-dt/tau_c) [s]");
    v.choice("critic", critic, "the critic whose TD error drives the actor");
    SignalMixKeys mix_keys{mix, actor.actor.time_rule};
    v.nested("signal_mix", mix_keys);
  }
};

// r_int(t) = the critic's TD error r~(t) + gamma_c V(t) - V(t-1), its weights from
// derive_seed(seed, "critic").
class CriticSignal final : public ActorSignal {
 public:
  // Throws UsageError "tau_c: ..." for a discount that is not in (0, 1) at dt, "critic.KEY: ..."
  // for a critic that refuses its parameters.
  CriticSignal(const CacParams& p, double dt, int obs_dim, std::uint64_t seed);

  void begin_episode() override;
  double step(std::span<const double> obs, double reward, bool first) override;
  double end_episode(std::span<const double> obs, double reward, EpisodeEnd end,
                     bool first) override;
  double value() const override { return v_; }
  bool finite() const override;
  void save(nlohmann::json& agent) const override;
  std::string_view required_state() const override { return "critic"; }
  void restore(const nlohmann::json& state) override;
  void restore_episode(const nlohmann::json& episode) override;

  double gamma_c() const { return critic_->gamma(); }
  Critic& critic() { return *critic_; }
  const Critic& critic() const { return *critic_; }

 private:
  std::unique_ptr<Critic> critic_;
  double v_ = 0.0;       // V(t)
  double v_prev_ = 0.0;  // V(t-1)
};

}  // namespace cac::core
