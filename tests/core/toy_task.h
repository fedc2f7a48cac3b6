// A tiny unstable balancing task for learner tests (no physics library: core must not know
// any). theta'' = kGain * (theta - kPush * a); failure at |theta| > kLimit, time-out after
// max_steps. Observations are scaled like the cart-pole prototype's.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <initializer_list>
#include <vector>

#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/agent.h"

namespace cac::core::test {

// `cfg` with the --set assignments applied as one batch (selectors first).
inline AgentConfig configured(AgentConfig cfg, std::initializer_list<const char*> sets) {
  std::vector<Setting> s;
  for (const char* a : sets) s.push_back(parse_assignment(a));
  apply_settings(cfg, std::move(s));
  return cfg;
}
inline AgentConfig configured(std::initializer_list<const char*> sets) {
  return configured(AgentConfig{}, sets);
}

// The learner configured like the cart-pole prototype (spec §5; the presets live in tasks/,
// which core's tests must not use): core's defaults with H = 7, hidden init U(+-1), bias input
// 1, readout 1 on h_1, value in reward units, terminal tail.
inline AgentConfig toy_agent_config() {
  return configured({"critic.hidden_units=7", "critic.hidden_init_range=1", "critic.bias_input=1",
                     "critic.readout_init_first=1", "critic.reward_units=true",
                     "critic.terminal_tail=true"});
}

struct ToyTask {
  static constexpr double kDt = 0.01;    // [s]
  static constexpr double kGain = 10.0;  // [1/s^2]
  static constexpr double kPush = 1.0;   // [rad per action unit]
  static constexpr double kLimit = 0.6;  // [rad]
  static constexpr double kThetaScale = 0.3;
  static constexpr double kOmegaScale = 1.5;
  int max_steps = 200;
  double theta = 0.0;
  double omega = 0.0;

  std::array<double, 2> obs() const { return {theta / kThetaScale, omega / kOmegaScale}; }

  // Runs one episode of `agent`; calls on_step(t, obs, reward) after each act (for recording).
  template <class OnStep>
  int run_episode(Agent& agent, Rng& rng, OnStep on_step) {
    theta = rng.uniform(-0.05, 0.05);
    omega = 0.0;
    agent.begin_episode();
    double reward = 0.0;
    std::array<double, 1> action{};
    for (int t = 0;; ++t) {
      const auto x = obs();
      if (std::abs(theta) > kLimit) {
        agent.end_episode(x, -1.0, EpisodeEnd::Terminated);
        return t;
      }
      if (t == max_steps) {
        agent.end_episode(x, reward, EpisodeEnd::Truncated);
        return t;
      }
      agent.act(x, reward, action);
      on_step(t, x, reward);
      omega += kDt * kGain * (theta - kPush * action[0]);
      theta += kDt * omega;
      reward = 0.0;
    }
  }
  int run_episode(Agent& agent, Rng& rng) {
    return run_episode(agent, rng, [](int, const std::array<double, 2>&, double) {});
  }
};

}  // namespace cac::core::test
