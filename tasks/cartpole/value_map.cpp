// The value map: one noise-free first step per grid point.
#include "cac/tasks/cartpole/value_map.h"

#include <array>
#include <cmath>
#include <numbers>

#include "cac/base/error.h"

namespace cac::tasks {

std::vector<ValueMapPoint> value_map(core::Agent& agent, CartPoleTask& task,
                                     const ValueMapGrid& g) {
  if (g.theta_points < 2 || g.theta_dot_points < 2) {
    throw UsageError("value map: needs at least 2 points on each axis");
  }
  if (!(std::isfinite(g.theta_dot_max) && g.theta_dot_max > 0.0)) {
    throw UsageError("value map: theta_dot_max must be finite and > 0");
  }
  agent.set_exploration(false);
  std::vector<ValueMapPoint> out;
  out.reserve(static_cast<std::size_t>(g.theta_points) * g.theta_dot_points);
  std::array<double, CartPoleTask::action_dim()> action{};
  for (int j = 0; j < g.theta_dot_points; ++j) {
    const double thd = -g.theta_dot_max + 2.0 * g.theta_dot_max * j / (g.theta_dot_points - 1);
    for (int i = 0; i < g.theta_points; ++i) {
      const double th = -std::numbers::pi + 2.0 * std::numbers::pi * i / (g.theta_points - 1);
      const auto obs = task.reset_to({g.x, g.x_dot, th, thd});
      agent.begin_episode();
      agent.act(obs, 0.0, action);
      out.push_back({th, thd, agent.value(), action[0]});
    }
  }
  return out;
}

}  // namespace cac::tasks
