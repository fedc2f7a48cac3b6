// What tasks drive: the learner as an agent with a Gymnasium/dm_env-style episode protocol,
// the factory and versioned save/load. The configuration is in core/agent_config.h, the
// algorithms in core/algos/registry.h.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string_view>

#include <nlohmann/json.hpp>

#include "cac/core/agent_config.h"

namespace cac::core {

enum class EpisodeEnd {
  Terminated,  // failure: absorbing state, V(T) = 0, critic tail
  Truncated,   // time-out: bootstrap on V(T) from x(T), clear traces without tail
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string_view algo() const = 0;  // its registered name ("cac", ...)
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

// The shape of an agent to build: control period, dimensions, seed.
struct AgentShape {
  double dt = 0.01;  // [s]
  int obs_dim = 1;
  int action_dim = 1;
  std::uint64_t seed = 1;
};

// The agent of cfg's algorithm (core/algos/registry.cpp). Throws cac::UsageError on a bad
// configuration, dt <= 0 or dimensions < 1.
std::unique_ptr<Agent> make_agent(const AgentConfig& cfg, double dt, int obs_dim, int action_dim,
                                  std::uint64_t seed);

// Versioned JSON. load_agent throws cac::UsageError "<file>: <problem>" for a missing,
// corrupt, truncated, wrong-format, wrong-version or wrong-shape file. Version 2 holds the
// configuration as a tree of variants and one state per supervised-trace unit; version 1
// (0.2.0) is read too.
inline constexpr const char* kAgentFormat = "cac-agent";
inline constexpr int kAgentFormatVersion = 2;
inline constexpr int kAgentFormatOldest = 1;
std::unique_ptr<Agent> load_agent(const std::filesystem::path& file);
std::unique_ptr<Agent> agent_from_json(const nlohmann::json& j);  // errors without the file name
void save_agent(const Agent& agent, const std::filesystem::path& file);  // atomic

}  // namespace cac::core
