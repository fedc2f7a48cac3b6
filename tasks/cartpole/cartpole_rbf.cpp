// The cart-pole's Gaussian grid (evenly spaced centres, widths equal to the spacing) and the
// gated upright linear features.
#include "cac/tasks/cartpole/cartpole_rbf.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "cac/base/error.h"
#include "cac/tasks/cartpole/cartpole_task.h"

namespace cac::tasks {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMinLineCentres = 2;    // a line axis spans +-max: both ends are centres
constexpr int kMinCircleCentres = 3;  // fewer cannot tell left from right on the circle

// n centres evenly over [-half_range, half_range], width the spacing.
core::RbfAxis line(const char* name, int n, double half_range) {
  core::RbfAxis a{name, {}, 2.0 * half_range / (n - 1), 0.0};
  for (int k = 0; k < n; ++k) a.centers.push_back(-half_range + k * a.width);
  return a;
}

void require_count(const char* key, int n, int min) {
  if (n < min) {
    throw UsageError(std::string("task.rbf.") + key + " must be an integer >= " +
                     std::to_string(min) + ", got " + std::to_string(n));
  }
}

void require_range(const char* key, double v) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw UsageError(std::string("task.rbf.") + key + " must be finite and > 0");
  }
}

}  // namespace

void validate_rbf_grid(const RbfGrid& g) {
  require_count("x", g.x, kMinLineCentres);
  require_count("x_dot", g.x_dot, kMinLineCentres);
  require_count("theta", g.theta, kMinCircleCentres);
  require_count("theta_dot", g.theta_dot, kMinLineCentres);
  require_range("x_dot_max", g.x_dot_max);
  require_range("theta_dot_max", g.theta_dot_max);
  require_range("gate_power", g.gate_power);
  require_range("upright_theta_scale", g.upright_theta_scale);
  require_range("upright_theta_dot_scale", g.upright_theta_dot_scale);
}

int rbf_code_dim(const RbfGrid& g) {
  return g.x * g.x_dot * g.theta * g.theta_dot + (g.upright_linear ? kUprightFeatures : 0) +
         (g.upright_quadratic ? kUprightQuadraticFeatures : 0);
}

double upright_gate(double theta, double power) {
  return std::pow(0.5 * (1.0 + std::cos(theta)), power);
}

void upright_features(const RbfGrid& g, double fail_x, std::span<const double, 4> state,
                      std::span<double> out) {
  if (out.size() != kUprightFeatures) {
    throw std::invalid_argument("upright_features: wrong output size");
  }
  const double gate = upright_gate(state[2], g.gate_power);
  out[0] = gate * state[2] / g.upright_theta_scale;
  out[1] = gate * state[3] / g.upright_theta_dot_scale;
  out[2] = gate * state[0] / fail_x;
  out[3] = gate * state[1] / g.x_dot_max;
}

void upright_quadratic_features(const RbfGrid& g, double fail_x, std::span<const double, 4> state,
                                std::span<double> out) {
  if (out.size() != kUprightQuadraticFeatures) {
    throw std::invalid_argument("upright_quadratic_features: wrong output size");
  }
  const double gate = upright_gate(state[2], g.gate_power);
  const std::array<double, kUprightFeatures> q{state[2] / g.upright_theta_scale,
                                               state[3] / g.upright_theta_dot_scale,
                                               state[0] / fail_x, state[1] / g.x_dot_max};
  std::size_t n = 0;
  out[n++] = gate;
  for (std::size_t i = 0; i < q.size(); ++i) {
    for (std::size_t j = i; j < q.size(); ++j) out[n++] = gate * q[i] * q[j];
  }
}

core::RbfCode cartpole_rbf_code(const RbfGrid& g, double fail_x) {
  validate_rbf_grid(g);
  core::RbfAxis theta{"theta", {}, kTwoPi / g.theta, kTwoPi};
  for (int k = 0; k < g.theta; ++k) theta.centers.push_back(k * theta.width);
  return core::RbfCode({line("x", g.x, fail_x), line("x_dot", g.x_dot, g.x_dot_max),
                        std::move(theta), line("theta_dot", g.theta_dot, g.theta_dot_max)});
}

void RbfObservationParams::validate(std::string_view /*prefix*/) const { validate_rbf_grid(rbf); }

const RbfGrid& rbf_grid(const CartPoleTaskParams& task) {
  return task.observation.as<RbfObservationParams>().rbf;
}

RbfGrid& rbf_grid(CartPoleTaskParams& task) {
  return task.observation.as<RbfObservationParams>().rbf;
}

}  // namespace cac::tasks
