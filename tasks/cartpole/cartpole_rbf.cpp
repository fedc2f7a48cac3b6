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

int upright_grid_axes(const RbfGrid& g) { return g.upright_grid_cart ? 4 : 2; }

// Checks the whole grid first, so a bad key is named as task.rbf.<key>.
core::GridCodeParams upright_grid_params(const RbfGrid& g) {
  validate_rbf_grid(g);
  if (g.upright_grid == 0) throw std::invalid_argument("UprightGrid: upright_grid is off");
  core::GridCodeParams p;
  p.centres = g.upright_grid;
  p.range = g.upright_grid_range;
  return p;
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
  long long grid_units = 1;
  for (const int n : {g.x, g.x_dot, g.theta, g.theta_dot}) {
    grid_units *= n;
    if (grid_units > kMaxRbfGridUnits) {
      throw UsageError("task.rbf.x * x_dot * theta * theta_dot: the grid's units exceed " +
                       std::to_string(kMaxRbfGridUnits));
    }
  }
  require_range("x_dot_max", g.x_dot_max);
  require_range("theta_dot_max", g.theta_dot_max);
  require_range("gate_power", g.gate_power);
  require_range("upright_theta_scale", g.upright_theta_scale);
  require_range("upright_theta_dot_scale", g.upright_theta_dot_scale);
  require_range("upright_grid_range", g.upright_grid_range);
  if (g.energy != 0) require_count("energy", g.energy, kMinLineCentres);
  if (g.energy > core::kMaxActorCodeUnits) {
    throw UsageError("task.rbf.energy must be <= " + std::to_string(core::kMaxActorCodeUnits) +
                     ", got " + std::to_string(g.energy));
  }
  if (g.energy_cart != 0) {
    require_count("energy_cart", g.energy_cart, kMinLineCentres);
    if (g.energy == 0) throw UsageError("task.rbf.energy_cart needs task.rbf.energy > 0");
    if (static_cast<long long>(g.energy) * g.energy_cart > core::kMaxActorCodeUnits) {
      throw UsageError("task.rbf.energy_cart: energy * energy_cart inputs exceed " +
                       std::to_string(core::kMaxActorCodeUnits));
    }
  }
  if (!std::isfinite(g.energy_lo)) throw UsageError("task.rbf.energy_lo must be finite");
  if (!(std::isfinite(g.energy_hi) && g.energy_hi > g.energy_lo)) {
    throw UsageError("task.rbf.energy_hi must be finite and > task.rbf.energy_lo");
  }
  if (g.upright_grid != 0) {
    require_count("upright_grid", g.upright_grid, kMinLineCentres);
    long long units = 1;
    for (int a = 0; a < upright_grid_axes(g); ++a) {
      units *= g.upright_grid;
      if (units > core::kMaxActorCodeUnits) {
        throw UsageError("task.rbf.upright_grid: " + std::to_string(g.upright_grid) + "^" +
                         std::to_string(upright_grid_axes(g)) + " units exceed " +
                         std::to_string(core::kMaxActorCodeUnits));
      }
    }
  }
}

int rbf_code_dim(const RbfGrid& g) {
  return g.x * g.x_dot * g.theta * g.theta_dot + (g.upright_linear ? kUprightFeatures : 0) +
         (g.upright_quadratic ? kUprightQuadraticFeatures : 0) + upright_grid_dim(g) +
         energy_code_dim(g);
}

int energy_code_dim(const RbfGrid& g) { return g.energy * (g.energy_cart > 0 ? g.energy_cart : 1); }

int upright_grid_dim(const RbfGrid& g) {
  if (g.upright_grid == 0) return 0;
  long long units = 1;
  for (int a = 0; a < upright_grid_axes(g); ++a) units *= g.upright_grid;
  return static_cast<int>(g.upright_grid_odd ? units / 2 : units);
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

UprightGrid::UprightGrid(const RbfGrid& grid, double fail_x)
    : g_(grid),
      fail_x_(fail_x),
      code_(upright_grid_params(grid), upright_grid_axes(grid), grid.upright_grid_odd) {}

void UprightGrid::features(std::span<const double, 4> state, std::span<double> out) const {
  if (out.size() != static_cast<std::size_t>(code_.dim())) {
    throw std::invalid_argument("UprightGrid::features: wrong output size");
  }
  q_ = {state[2] / g_.upright_theta_scale, state[3] / g_.upright_theta_dot_scale,
        state[0] / fail_x_, state[1] / g_.x_dot_max};
  code_.encode(std::span<const double>(q_).first(static_cast<std::size_t>(upright_grid_axes(g_))),
               out);
  const double gate = upright_gate(state[2], g_.gate_power);
  for (double& f : out) f *= gate;
}

double scaled_pole_energy(double theta, double theta_dot, double half_length, double gravity) {
  return half_length * theta_dot * theta_dot / (3.0 * gravity) + 0.5 * (std::cos(theta) - 1.0);
}

namespace {

core::RbfCode energy_code(const RbfGrid& g) {
  validate_rbf_grid(g);
  if (g.energy == 0) throw std::invalid_argument("EnergyCode: energy is off");
  core::RbfAxis e{"energy", {}, (g.energy_hi - g.energy_lo) / (g.energy - 1), 0.0};
  for (int k = 0; k < g.energy; ++k) e.centers.push_back(g.energy_lo + k * e.width);
  if (g.energy_cart == 0) return core::RbfCode({std::move(e)});
  return core::RbfCode({std::move(e), line("x_dot", g.energy_cart, g.x_dot_max)});
}

}  // namespace

EnergyCode::EnergyCode(const RbfGrid& grid, double half_length, double gravity)
    : g_(grid), half_length_(half_length), gravity_(gravity), code_(energy_code(grid)) {
  if (!(std::isfinite(half_length) && half_length > 0.0 && std::isfinite(gravity) &&
        gravity > 0.0)) {
    throw UsageError("task.rbf.energy needs a pole half-length and a gravity that are > 0");
  }
}

void EnergyCode::features(std::span<const double, 4> state, std::span<double> out) const {
  if (out.size() != static_cast<std::size_t>(code_.units())) {
    throw std::invalid_argument("EnergyCode::features: wrong output size");
  }
  const double e = scaled_pole_energy(state[2], state[3], half_length_, gravity_);
  const std::array<double, 2> in{e, state[1]};
  code_.encode(std::span<const double>(in).first(static_cast<std::size_t>(code_.dims())), out);
  double phase = state[3] * std::cos(state[2]) / g_.theta_dot_max;
  if (g_.energy_gated) phase *= 1.0 - upright_gate(state[2], g_.gate_power);
  for (double& f : out) f *= phase;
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
