// The actor-critic agent: the RL-neuron actor driven by a pluggable signal r_int
// (core/actor_signal.h): a critic's TD error (algo cac, spec §4, paper eq. 10) or the reward
// minus an EWMA baseline (algo pg). It owns the step order, the episode protocol and the save
// format; the algorithms of core/algos/ build it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "cac/core/actor.h"
#include "cac/core/actor_code.h"
#include "cac/core/actor_setup.h"
#include "cac/core/actor_signal.h"
#include "cac/core/agent.h"

namespace cac::core {

class ActorCriticAgent final : public Agent {
 public:
  // Actor from derive_seed(seed, "actor") whatever the signal, so switching algorithm or
  // critic kind leaves the actor's initialisation and noise unchanged. cfg (saved with the
  // agent) is validated by make_agent; `actor` is its actor setup.
  ActorCriticAgent(const AgentConfig& cfg, const ActorSetup& actor,
                   std::unique_ptr<ActorSignal> signal, const AgentShape& shape);

  std::string_view algo() const override { return cfg_.algo_name(); }
  void begin_episode() override;
  void act(std::span<const double> obs, double reward, std::span<double> action) override;
  void end_episode(std::span<const double> obs, double reward, EpisodeEnd end) override;
  double value() const override { return signal_->value(); }
  double intrinsic_reward() const override { return r_int_; }
  void set_exploration(bool on) override { actor_.set_exploration(on); }
  int observation_dim() const override { return obs_dim_; }
  int action_dim() const override { return action_dim_; }
  bool finite() const override;
  nlohmann::json to_json() const override;
  void restore_state(const nlohmann::json& state) override;

  const AgentConfig& config() const { return cfg_; }
  ActorSignal& signal() { return *signal_; }
  const ActorSignal& signal() const { return *signal_; }
  Actor& actor() { return actor_; }
  const Actor& actor() const { return actor_; }

 private:
  void check_obs(std::span<const double> obs) const;
  // The actor learns from r_int(t), except at t = 0; at a failure with its failure step.
  void drive(double r_int, bool failure = false);

  AgentConfig cfg_;
  double dt_;
  int obs_dim_;
  int action_dim_;
  std::uint64_t seed_;
  std::unique_ptr<ActorSignal> signal_;
  std::unique_ptr<ActorCode> code_;  // the actor's input code (none: nullptr)
  std::vector<double> coded_;        // its output, the actor's input
  Actor actor_;
  bool first_step_ = true;  // t = 0 of an episode: no r_int yet
  double r_int_ = 0.0;
  // r(1) + ... + r(t) of this episode (the reward of t = 0, before any action, is not one):
  // the actor's step schedule reads it at the episode's end.
  double episode_return_ = 0.0;
};

}  // namespace cac::core
