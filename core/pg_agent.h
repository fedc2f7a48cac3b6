// The direct policy-gradient baseline: the same RL-neuron actor driven by r_int(t) = r(t) - b,
// with b an optional exponential moving average of the reward; no critic.
#pragma once

#include "core/actor.h"
#include "core/agent.h"

namespace cac::core {

class PgAgent final : public Agent {
 public:
  // Actor from derive_seed(seed, "actor"): the same initial weights and noise as a CacAgent.
  PgAgent(const AgentConfig& cfg, double dt, int obs_dim, int action_dim, std::uint64_t seed);

  std::string_view algo() const override { return "pg"; }
  void begin_episode() override;
  void act(std::span<const double> obs, double reward, std::span<double> action) override;
  void end_episode(std::span<const double> obs, double reward, EpisodeEnd end) override;
  double value() const override { return 0.0; }
  double intrinsic_reward() const override { return r_int_; }
  void set_exploration(bool on) override { actor_.set_exploration(on); }
  int observation_dim() const override { return obs_dim_; }
  int action_dim() const override { return action_dim_; }
  bool finite() const override;
  nlohmann::json to_json() const override;
  void restore_state(const nlohmann::json& state) override;

  double baseline() const { return baseline_; }
  Actor& actor() { return actor_; }
  const Actor& actor() const { return actor_; }

 private:
  // r_int = r - b (b before it sees r, so the baseline never contains the current reward),
  // then b <- b + beta (r - b). Carried across episodes.
  void learn_from(double reward);

  AgentConfig cfg_;
  double dt_;
  int obs_dim_;
  int action_dim_;
  std::uint64_t seed_;
  Actor actor_;
  bool first_step_ = true;
  double baseline_ = 0.0;
  double r_int_ = 0.0;
};

}  // namespace cac::core
