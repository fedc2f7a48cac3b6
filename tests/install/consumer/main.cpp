// The consumer's program: a CAC agent learns on the Bullet cart-pole for a few episodes through
// the installed headers and libraries alone. Exit 0 if every weight stays finite and each
// episode ran; prints the package version and the episode lengths.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include <cac/core/agent.h>
#include <cac/core/agent_config.h>
#include <cac/sim/cartpole_engine.h>
#include <cac/sim/cartpole_types.h>

namespace {

constexpr double kDtS = 0.02;            // [s] control step
constexpr double kForceMaxN = 10.0;      // [N] force at action +-1 (Barto et al.'s bang-bang)
constexpr double kThetaLimitRad = 0.21;  // [rad] ~12 degrees: the pole has fallen
constexpr double kTrackHalfM = 2.4;      // [m] the cart has left its track
constexpr double kStartThetaRad = 0.05;  // [rad] a lean the agent must correct
constexpr int kEpisodes = 20;
constexpr int kMaxSteps = 500;

}  // namespace

int main() {
  std::printf("cac package %s\n", CAC_PACKAGE_VERSION);
  const std::unique_ptr<cac::core::Agent> agent =
      cac::core::make_agent(cac::core::AgentConfig{}, kDtS, 4, 1, 1);
  const std::unique_ptr<cac::sim::CartPoleEngine> engine =
      cac::sim::make_engine(cac::sim::Engine::Bullet, cac::sim::Integrator::SemiImplicitEuler,
                            cac::sim::CartPoleParams{});
  int total = 0;
  for (int episode = 1; episode <= kEpisodes; ++episode) {
    engine->reset(cac::sim::CartPoleState{0.0, 0.0, kStartThetaRad, 0.0});
    agent->begin_episode();
    double reward = 0.0;
    int steps = 0;
    bool failed = false;
    std::array<double, 4> obs{};
    std::array<double, 1> action{};
    while (steps < kMaxSteps) {
      const cac::sim::CartPoleState s = engine->state();
      obs = {s.x, s.x_dot, s.theta, s.theta_dot};
      failed = std::abs(s.theta) > kThetaLimitRad || std::abs(s.x) > kTrackHalfM;
      if (failed) break;
      agent->act(obs, reward, action);
      engine->step_force(kForceMaxN * action[0], kDtS);
      reward = 0.0;
      ++steps;
    }
    agent->end_episode(
        obs, failed ? -1.0 : 0.0,
        failed ? cac::core::EpisodeEnd::Terminated : cac::core::EpisodeEnd::Truncated);
    std::printf("episode %d: %d steps\n", episode, steps);
    total += steps;
    if (steps < 1) return 1;
  }
  if (!agent->finite()) {
    std::printf("non-finite weights\n");
    return 1;
  }
  std::printf("%d steps in %d episodes, weights finite\n", total, kEpisodes);
  return 0;
}
