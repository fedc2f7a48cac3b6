// The CAC agent: a critic (cascade, linear or none) and the RL-neuron actor coupled by the
// intrinsic reward r_int(t) = r(t) + gamma_c V(t) - V(t-1) (spec §4, paper eq. 10).
#pragma once

#include <memory>

#include "core/actor.h"
#include "core/agent.h"
#include "core/critic.h"

namespace cac::core {

class CacAgent final : public Agent {
 public:
  // Critic weights from derive_seed(seed, "critic"), actor from derive_seed(seed, "actor"), so
  // switching critic kind leaves the actor's initialisation and noise unchanged.
  CacAgent(const AgentConfig& cfg, double dt, int obs_dim, int action_dim, std::uint64_t seed);

  std::string_view algo() const override { return "cac"; }
  void begin_episode() override;
  void act(std::span<const double> obs, double reward, std::span<double> action) override;
  void end_episode(std::span<const double> obs, double reward, EpisodeEnd end) override;
  double value() const override { return v_; }
  double intrinsic_reward() const override { return r_int_; }
  void set_exploration(bool on) override { actor_.set_exploration(on); }
  int observation_dim() const override { return obs_dim_; }
  int action_dim() const override { return action_dim_; }
  bool finite() const override;
  nlohmann::json to_json() const override;
  void restore_state(const nlohmann::json& state) override;

  double gamma_c() const { return critic_params_.gamma; }
  bool reward_units() const { return critic_params_.reward_units; }
  const CascadeCriticParams& critic_params() const { return critic_params_; }  // effective
  Critic& critic() { return *critic_; }
  const Critic& critic() const { return *critic_; }
  Actor& actor() { return actor_; }
  const Actor& actor() const { return actor_; }

 private:
  AgentConfig cfg_;
  CascadeCriticParams critic_params_;
  double dt_;
  int obs_dim_;
  int action_dim_;
  std::uint64_t seed_;
  std::unique_ptr<Critic> critic_;
  Actor actor_;
  bool first_step_ = true;  // no V(t-1) yet in this episode
  double v_ = 0.0;          // V(t)
  double v_prev_ = 0.0;     // V(t-1)
  double r_int_ = 0.0;
};

}  // namespace cac::core
