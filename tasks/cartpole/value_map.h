// The value map of a trained agent: V and the greedy action over a (theta, theta_dot) grid at
// a given cart state, read without learning. Shows which part of a swing-up learner fails: the
// critic's value map or the actor's policy (docs/swingup.md).
#pragma once

#include <vector>

#include "cac/core/agent.h"
#include "cac/tasks/cartpole/cartpole_task.h"

namespace cac::tasks {

struct ValueMapGrid {
  int theta_points = 73;       // over [-pi, pi], both ends included
  int theta_dot_points = 49;   // over [-theta_dot_max, theta_dot_max]
  double theta_dot_max = 8.0;  // [rad/s]
  double x = 0.0;              // [m] the cart's position
  double x_dot = 0.0;          // [m/s] the cart's velocity
};

struct ValueMapPoint {
  double theta = 0.0;      // [rad]
  double theta_dot = 0.0;  // [rad/s]
  double value = 0.0;      // V of the observation (0 without a critic)
  double action = 0.0;     // the greedy (noise-free) action, in [-1, 1] before the task's scale
};

// theta fastest. Each point is the first step of a fresh episode with exploration off: the
// traces are empty there, so neither the critic nor the actor changes its weights (the agent's
// traces and episode state do change). Throws UsageError for a grid with fewer than 2 points
// per axis or a bad range.
std::vector<ValueMapPoint> value_map(core::Agent& agent, CartPoleTask& task,
                                     const ValueMapGrid& grid);

}  // namespace cac::tasks
