// What drives the actor of the actor-critic agent: the scalar r_int(t) it learns from. A
// critic's TD error r~(t) + gamma V(t) - V(t-1) (algo cac, core/algos/cac.h; with critic none
// V == 0, so the actor gets the reward itself), or the reward minus an EWMA baseline, r(t) - b
// (algo pg, core/algos/pg.h). An algorithm registered in core/algos/registry.cpp supplies one.
#pragma once

#include <span>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "cac/core/agent.h"

namespace cac::core {

class ActorSignal {
 public:
  virtual ~ActorSignal() = default;
  // Start of an episode: clears the episode state (and a critic's traces).
  virtual void begin_episode() = 0;
  // r(t) arrived with x(t); returns r_int(t). `first` marks t = 0 of an episode, whose r(0) is
  // the protocol's placeholder: the return value is then not used.
  virtual double step(std::span<const double> obs, double reward, bool first) = 0;
  // The episode ended at T with r(T) and x(T); returns r_int(T) (not used when `first`).
  virtual double end_episode(std::span<const double> obs, double reward, EpisodeEnd end,
                             bool first) = 0;
  virtual double value() const = 0;  // V(t) of the last step, 0 without a critic
  virtual bool finite() const = 0;
  // Save format: adds this signal's part to the agent's document (top level and "state").
  virtual void save(nlohmann::json& agent) const = 0;
  // The key of "state" that must exist besides "actor" ("" if none), for the message on a
  // file that lacks it.
  virtual std::string_view required_state() const = 0;
  // Restores what save() wrote: from "state", then from "state.episode". Throw UsageError.
  virtual void restore(const nlohmann::json& state) = 0;
  virtual void restore_episode(const nlohmann::json& episode) = 0;
};

}  // namespace cac::core
