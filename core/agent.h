// What tasks drive: the learner as an agent with a Gymnasium/dm_env-style episode protocol,
// its configuration (every key reachable by --set), the factory and versioned save/load.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/actor.h"
#include "core/cascade_critic.h"

namespace cac::core {

enum class EpisodeEnd {
  Terminated,  // failure: absorbing state, V(T) = 0, critic tail
  Truncated,   // time-out: bootstrap on V(T) from x(T), clear traces without tail
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string_view algo() const = 0;  // "cac" | "pg"
  // Clears every trace (defensive if the previous episode was not ended) and the episode state.
  virtual void begin_episode() = 0;
  // x(t) and r(t) (r = 0 at the first step of an episode); writes a(t) in [-1,1]^action_dim.
  // Allocation-free.
  virtual void act(std::span<const double> obs, double reward, std::span<double> action) = 0;
  // Episode ended at step T with r(T) and x(T). No action is produced.
  virtual void end_episode(std::span<const double> obs, double reward, EpisodeEnd end) = 0;
  virtual double value() const = 0;             // V(t) of the last step (0 without a critic)
  virtual double intrinsic_reward() const = 0;  // r_int(t) of the last step (0 at t = 0)
  // Off => the actor emits its mean action, its traces stay clear, so it does not learn; the
  // critic (if any) keeps learning.
  virtual void set_exploration(bool on) = 0;
  virtual int observation_dim() const = 0;
  virtual int action_dim() const = 0;
  virtual bool finite() const = 0;  // false if any weight or trace is NaN/inf
  // The whole learner, versioned: format, configuration, shapes, weights, traces, RNG state.
  virtual nlohmann::json to_json() const = 0;
  // Restores the "state" object of to_json() into an agent built from the same configuration
  // and shapes; throws cac::UsageError describing the problem.
  virtual void restore_state(const nlohmann::json& state) = 0;
};

// Cart-pole critic defaults (spec §5): H = 7, hidden init U(+-1), bias input 1, readout 1 on
// h_1, target in reward units, terminal tail. gamma and the step sizes are derived per dt by
// the agent (see effective_critic_params).
CascadeCriticParams cartpole_critic_defaults();

struct AgentConfig {
  std::string algo = "cac";             // "cac" | "pg"
  std::string critic_kind = "cascade";  // "cascade" | "linear" | "none" (V == 0)
  double tau_c = 0.5;                   // [s] critic trace time constant: gamma_c = exp(-dt/tau_c)
  // How the critic's step sizes are set: "dt-scaled" uses, for hidden and output alike,
  //   eps = critic_step_coef * (1 - gamma_c) * (dt / critic_step_dt_ref)
  // (spec §5's 1e-2 (1-gamma_c) (dt/0.01)); "fixed" uses critic.hidden_step/output_step as given.
  std::string critic_step_rule = "dt-scaled";
  double critic_step_coef = 1e-2;    // [1] coefficient of the dt-scaled rule
  double critic_step_dt_ref = 0.01;  // [s] control period at which the coefficient was tuned
  // Under the dt-scaled rule the readout (and the linear critic) gets
  // critic_readout_step_ratio * eps, the hidden units eps. 1 = the same step for both.
  double critic_readout_step_ratio = 1.0;
  double pg_baseline_rate = 1e-3;    // beta per step of the PG EWMA baseline; 0 = no baseline
  ActorParams actor;
  CascadeCriticParams critic = cartpole_critic_defaults();  // gamma ignored: derived from tau_c

  // Throws cac::UsageError naming the first bad key ("actor.noise_std", "tau_c", ...).
  void validate() const;

  template <class V>
  void visit(V& v) {
    v("algo", algo, "learning algorithm: cac (actor-critic) | pg (direct policy gradient)");
    v("critic_kind", critic_kind, "critic of the cac agent: cascade | linear | none (V = 0)");
    v("tau_c", tau_c, "critic trace time constant, gamma_c = exp(-dt/tau_c) [s]");
    v("critic_step_rule", critic_step_rule,
      "dt-scaled: critic steps = critic_step_coef*(1-gamma_c)*dt/critic_step_dt_ref; "
      "fixed: critic.hidden_step/output_step");
    v("critic_step_coef", critic_step_coef, "coefficient of the dt-scaled critic step rule [1]");
    v("critic_step_dt_ref", critic_step_dt_ref,
      "reference control period of the dt-scaled rule [s]");
    v("critic_readout_step_ratio", critic_readout_step_ratio,
      "dt-scaled rule: readout step = ratio * hidden step (1 = equal) [1]");
    v("pg_baseline_rate", pg_baseline_rate,
      "pg: rate beta of the EWMA reward baseline, 0 = no baseline [per step]");
    v.nested("actor", actor);
    v.nested("critic", critic);
  }
};

// The critic parameters an agent actually uses at control period dt [s]: gamma = exp(-dt/tau_c)
// and, under the dt-scaled rule, both step sizes from it. Validates the result.
CascadeCriticParams effective_critic_params(const AgentConfig& cfg, double dt);

// Throws cac::UsageError on a bad configuration, dt <= 0 or dimensions < 1.
std::unique_ptr<Agent> make_agent(const AgentConfig& cfg, double dt, int obs_dim, int action_dim,
                                  std::uint64_t seed);

// Versioned JSON. load_agent throws cac::UsageError "<file>: <problem>" for a missing,
// corrupt, truncated, wrong-format, wrong-version or wrong-shape file.
inline constexpr int kAgentFormatVersion = 1;
std::unique_ptr<Agent> load_agent(const std::filesystem::path& file);
std::unique_ptr<Agent> agent_from_json(const nlohmann::json& j);  // errors without the file name
void save_agent(const Agent& agent, const std::filesystem::path& file);  // atomic

}  // namespace cac::core
