// The cart-pole's normalized Gaussian grid (a Doya 2000 style NGnet input code) over
// (x, x_dot, theta, theta_dot): theta on a circle, the others on lines, x fastest; and the
// optional upright linear features, a fixed gate around upright times the scaled state.
#pragma once

#include <array>
#include <span>

#include "core/rbf_code.h"
#include "tasks/cartpole/cartpole_task.h"

namespace cac::tasks {

// Centres evenly spaced: x over +-fail_x [m], x_dot over +-grid.x_dot_max [m/s], theta at
// k 2 pi / grid.theta from 0 (upright is a centre) [rad], theta_dot over +-grid.theta_dot_max
// [rad/s]. Each axis's Gaussian width is its centre spacing. Inputs in SI units, x from the
// track origin.
core::RbfCode cartpole_rbf_code(const RbfGrid& grid, double fail_x);

// Throws UsageError "task.rbf.<key> must be ..." for counts below the minimum or bad ranges.
void validate_rbf_grid(const RbfGrid& grid);

// The code's length: the grid's units, plus kUprightFeatures with grid.upright_linear, plus
// kUprightQuadraticFeatures with grid.upright_quadratic (in that order).
inline constexpr int kUprightFeatures = 4;
inline constexpr int kUprightQuadraticFeatures = 1 + kUprightFeatures * (kUprightFeatures + 1) / 2;
int rbf_code_dim(const RbfGrid& grid);

// g(theta) = ((1 + cos theta)/2)^power: 1 upright, 0 hanging, even, 2 pi-periodic, and
// exp(-power theta^2 / 4) to second order near upright.
double upright_gate(double theta, double power);

// The upright linear features of `state` = (x - origin, x_dot, wrapped theta, theta_dot) [SI]:
// g(theta) (theta/theta_s, theta_dot/theta_dot_s, x/fail_x, x_dot/x_dot_max) into `out` (size
// kUprightFeatures). Continuous across theta = +-pi, where the wrapped angle jumps, because g
// vanishes there. Throws std::invalid_argument on a wrong output size.
void upright_features(const RbfGrid& grid, double fail_x, std::span<const double, 4> state,
                      std::span<double> out);

// The upright quadratic features of `state` (as above): g(theta) (1, q_0 q_0, q_0 q_1, q_0 q_2,
// q_0 q_3, q_1 q_1, q_1 q_2, ..., q_3 q_3) with q the scaled state of upright_features (q_i =
// upright_features / g), into `out` (size kUprightQuadraticFeatures). Even under (theta,
// theta_dot, x, x_dot) -> -(...), and continuous across +-pi. Throws std::invalid_argument on
// a wrong output size.
void upright_quadratic_features(const RbfGrid& grid, double fail_x,
                                std::span<const double, 4> state, std::span<double> out);

}  // namespace cac::tasks
