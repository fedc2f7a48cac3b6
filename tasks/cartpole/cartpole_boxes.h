// The cart-pole's box observation of Barto, Sutton & Anderson (1983): 3 x 3 x 6 x 3 = 162
// boxes over (x, x_dot, theta, theta_dot), with x fastest in the box number as in their program.
#pragma once

#include "cac/core/box_code.h"

namespace cac::tasks {

// Inner edges (1983): x at +-0.8 m; x_dot at +-0.5 m/s; theta at 0, +-1, +-6 deg; theta_dot at
// +-50 deg/s. The outer edges are the failure limits: x at +-fail_x [m], theta at
// +-fail_theta_deg [deg] (1983: 2.4 m and 12 deg, so the outer theta boxes are 6-12 deg; under
// the paper's 36 deg they widen to 6-36 deg, still 162 boxes); the velocities are open-ended.
// Inputs in SI units: x [m] from the track origin, x_dot [m/s], theta [rad], theta_dot [rad/s].
core::BoxCode cartpole_box_code(double fail_x, double fail_theta_deg);

inline constexpr int kCartPoleBoxes = 162;

}  // namespace cac::tasks
