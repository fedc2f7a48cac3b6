// The cart-pole's normalized Gaussian grid (a Doya 2000 style NGnet input code) over
// (x, x_dot, theta, theta_dot): theta on a circle, the others on lines, x fastest; and the
// optional upright linear features, a fixed gate around upright times the scaled state.
#pragma once

#include <array>
#include <span>

#include <string_view>

#include "cac/core/codes/grid_code.h"
#include "cac/core/rbf_code.h"

namespace cac::tasks {

struct CartPoleTaskParams;

// Grid of the rbf observation: centre counts per axis and the velocity ranges they span. The x
// centres span +-fail_x, the theta centres the full circle; widths are the centre spacing.
struct RbfGrid {
  int x = 3;
  int x_dot = 3;
  int theta = 12;
  int theta_dot = 7;
  double x_dot_max = 3.0;      // [m/s] outer x_dot centres at +-this
  double theta_dot_max = 8.0;  // [rad/s] outer theta_dot centres (a full swing peaks at 7.7)
  // The upright linear features (docs/swingup.md): with upright_linear the code gains four
  // inputs g(theta) (theta/theta_s, theta_dot/theta_dot_s, x/fail_x, x_dot/x_dot_max), theta
  // wrapped, g = ((1 + cos theta)/2)^gate_power a fixed bump around upright (1 there, 0
  // hanging), so that one linear unit can express a balance controller near the top alone.
  bool upright_linear = false;
  double gate_power = 16.0;              // [1] g = exp(-gate_power theta^2 / 4) near upright
  double upright_theta_scale = 0.2;      // [rad] theta_s
  double upright_theta_dot_scale = 2.0;  // [rad/s] theta_dot_s
  // The upright quadratic features (docs/swingup.md, issue 24): with upright_quadratic the code
  // gains g(theta) (1, q_i q_j for i <= j) over the same scaled state q = (theta/theta_s,
  // theta_dot/theta_dot_s, x/fail_x, x_dot/x_dot_max), after the linear ones: with them a linear
  // read-out can form a peak at upright (g - q^T Q q), which the odd linear features cannot.
  bool upright_quadratic = false;
  // The upright local grid (issue 31, phase 7; docs/swingup.md): with upright_grid = n > 0 the
  // code gains g(theta) f(q), f the odd part b(q) - b(-q) of a normalized Gaussian grid of n
  // centres per axis over +-upright_grid_range (the actor code rbf-odd's grid), q = (theta/
  // theta_s, theta_dot/theta_dot_s), and with upright_grid_cart also (x/fail_x, x_dot/
  // x_dot_max): a local code near upright, so that one update moves the policy only where the
  // pole was, after the linear and quadratic features. With upright_grid_odd false (phase 9)
  // f is the whole grid b(q), n^axes units summing to 1: a code in which a critic's read-out
  // can peak (a value is even in the state; the odd part can only tilt it), for a critic that
  // reads it while the actor reads a prefix without it (agent.actor_code.kind = prefix).
  int upright_grid = 0;             // [count] centres per axis; 0 = off, else >= 2
  double upright_grid_range = 2.0;  // [scaled units of q] outer centres at +-this
  bool upright_grid_cart = false;   // the grid also over the cart's two scaled coordinates
  bool upright_grid_odd = true;     // f = b(q) - b(-q); false: f = b(q), the whole grid
  // The swing's energy code (issue 31, phase 10; docs/swingup.md): with energy = n > 0 the code
  // gains b_k(e) theta_dot cos(theta) / theta_dot_max, b a normalized Gaussian code of n centres
  // evenly over [energy_lo, energy_hi] (widths the spacing) and e the pole's mechanical energy
  // about a fixed pivot, scaled so that hanging at rest is -1 and upright at rest 0:
  // e = l theta_dot^2 / (3 g) + (cos theta - 1) / 2 (a uniform rod of half-length l). Its
  // read-out sum_k w_k b_k(e) theta_dot cos(theta) is Astrom and Furuta's energy pump
  // u = h(e) theta_dot cos(theta) for any h the code can draw: one update moves the swing on its
  // whole energy level, so a swing can learn to arrive with the energy of upright. Odd under
  // state -> -state (e even, theta_dot cos theta odd). With energy_gated the features are
  // multiplied by 1 - g(theta), so they vanish at upright and leave the catch to the upright
  // features.
  int energy = 0;             // [count] centres over e; 0 = off, else >= 2
  double energy_lo = -1.0;    // [1] the lowest centre (-1: hanging at rest)
  double energy_hi = 0.5;     // [1] the highest centre (0: upright at rest)
  bool energy_gated = false;  // multiply by 1 - g(theta)
  // With energy_cart = m > 0 (issue 31, phase 11) the energy code is a grid over (e, x_dot):
  // b_k(e) c_j(x_dot) theta_dot cos(theta) / theta_dot_max, c a normalized Gaussian code of m
  // centres over +-x_dot_max, e fastest; n m inputs. Its read-out is a pump h(e, x_dot) theta_dot
  // cos(theta) that can push less when the cart already runs fast.
  int energy_cart = 0;  // [count] centres over x_dot; 0 = off, else >= 2 (needs energy > 0)

  template <class V>
  void visit(V& v) {
    v("x", x, "centres on x over +-fail_x [count >= 2]");
    v("x_dot", x_dot, "centres on x_dot over +-x_dot_max [count >= 2]");
    v("theta", theta, "centres on the theta circle [count >= 3]");
    v("theta_dot", theta_dot, "centres on theta_dot over +-theta_dot_max [count >= 2]");
    v("x_dot_max", x_dot_max, "outer x_dot centres [m/s]");
    v("theta_dot_max", theta_dot_max, "outer theta_dot centres [rad/s]");
    v("upright_linear", upright_linear,
      "append g(theta) (theta/theta_s, theta_dot/theta_dot_s, x/fail_x, x_dot/x_dot_max)");
    v("gate_power", gate_power, "k of the upright gate g = ((1 + cos theta)/2)^k [> 0]");
    v("upright_theta_scale", upright_theta_scale, "theta_s of the upright features [rad]");
    v("upright_theta_dot_scale", upright_theta_dot_scale,
      "theta_dot_s of the upright features [rad/s]");
    v("upright_quadratic", upright_quadratic,
      "append g(theta) (1, q_i q_j for i <= j), q the scaled state of upright_linear");
    v("upright_grid", upright_grid,
      "append g(theta) (b(q) - b(-q)), a Gaussian grid of this many centres per axis over "
      "q = (theta/theta_s, theta_dot/theta_dot_s) [count; 0 = off, else >= 2]");
    v("upright_grid_range", upright_grid_range,
      "outer centres of the upright grid at +-this [scaled units of q, > 0]");
    v("upright_grid_cart", upright_grid_cart,
      "the upright grid also over (x/fail_x, x_dot/x_dot_max): four axes instead of two");
    v("upright_grid_odd", upright_grid_odd,
      "the upright grid's odd part b(q) - b(-q) (n^axes / 2 units); false: the whole grid b(q) "
      "(n^axes units), for a critic's code");
    v("energy", energy,
      "append b(e) theta_dot cos(theta) / theta_dot_max, b a Gaussian code of this many centres "
      "over the pole's scaled energy e (-1 hanging at rest, 0 upright at rest) [count; 0 = off, "
      "else >= 2]");
    v("energy_lo", energy_lo, "the energy code's lowest centre [scaled energy e, finite]");
    v("energy_hi", energy_hi,
      "the energy code's highest centre [scaled energy e, finite, > energy_lo]");
    v("energy_gated", energy_gated,
      "multiply the energy code by 1 - g(theta), so it vanishes at upright");
    v("energy_cart", energy_cart,
      "the energy code over (e, x_dot): this many centres over +-x_dot_max times each energy "
      "centre [count; 0 = off, else >= 2; needs energy > 0]");
  }
};

// The observation code rbf's parameters (tasks/cartpole/observations/rbf.cpp): keys rbf.*.
struct RbfObservationParams {
  RbfGrid rbf;

  void validate(std::string_view prefix) const;
  template <class V>
  void visit(V& v) {
    v.nested("rbf", rbf);
  }
};

// The grid of a task that observes rbf; std::logic_error for another observation (a bug).
const RbfGrid& rbf_grid(const CartPoleTaskParams& task);
RbfGrid& rbf_grid(CartPoleTaskParams& task);

// Centres evenly spaced: x over +-fail_x [m], x_dot over +-grid.x_dot_max [m/s], theta at
// k 2 pi / grid.theta from 0 (upright is a centre) [rad], theta_dot over +-grid.theta_dot_max
// [rad/s]. Each axis's Gaussian width is its centre spacing. Inputs in SI units, x from the
// track origin.
core::RbfCode cartpole_rbf_code(const RbfGrid& grid, double fail_x);

// The largest grid (x * x_dot * theta * theta_dot units) an rbf observation may have.
inline constexpr long long kMaxRbfGridUnits = 1 << 20;

// Throws UsageError "task.rbf.<key> must be ..." for counts below the minimum or bad ranges,
// a grid beyond kMaxRbfGridUnits, an upright grid or an energy code beyond
// core::kMaxActorCodeUnits.
void validate_rbf_grid(const RbfGrid& grid);

// The code's length: the grid's units, plus kUprightFeatures with grid.upright_linear, plus
// kUprightQuadraticFeatures with grid.upright_quadratic, plus upright_grid_dim(grid), plus
// energy_code_dim(grid) (in that order).
inline constexpr int kUprightFeatures = 4;
inline constexpr int kUprightQuadraticFeatures = 1 + kUprightFeatures * (kUprightFeatures + 1) / 2;
int rbf_code_dim(const RbfGrid& grid);

// The energy code's inputs: energy, times energy_cart when that is on; 0 when energy is off.
int energy_code_dim(const RbfGrid& grid);

// The upright grid's inputs: upright_grid^axes, axes 2 or 4 with upright_grid_cart; half of
// that rounded down with upright_grid_odd (the odd code pairs each unit with its mirror
// image); 0 when it is off.
int upright_grid_dim(const RbfGrid& grid);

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

// The upright local grid of `grid` (grid.upright_grid > 0, validated): features(state) =
// g(theta) (b(q) - b(-q)), with state and q as above, odd under state -> -state; with
// upright_grid_odd false g(theta) b(q), summing to g(theta). Continuous across +-pi and
// vanishing there, as the linear features. Not thread-safe (scratch).
class UprightGrid {
 public:
  UprightGrid(const RbfGrid& grid, double fail_x);
  int dim() const { return code_.dim(); }
  // Throws std::invalid_argument on a wrong output size.
  void features(std::span<const double, 4> state, std::span<double> out) const;

 private:
  RbfGrid g_;
  double fail_x_;
  core::GridCode code_;
  mutable std::array<double, 4> q_{};
};

// The pole's mechanical energy about a fixed pivot, scaled: e = l theta_dot^2 / (3 g) +
// (cos theta - 1) / 2, for a uniform rod of half-length l [m] under gravity g [m/s^2]; -1
// hanging at rest, 0 upright at rest, even in (theta, theta_dot), constant along a swing
// theta_ddot = 3 g sin(theta) / (4 l) about a fixed pivot.
double scaled_pole_energy(double theta, double theta_dot, double half_length, double gravity);

// The swing's energy code of `grid` (grid.energy > 0, validated): features(state) = b(e)
// theta_dot cos(theta) / theta_dot_max, times 1 - g(theta) with energy_gated; with energy_cart
// b(e) c(x_dot) instead (e fastest); state as above. b (and c) sum to 1, so the features sum to
// the phase term. Not thread-safe (scratch).
class EnergyCode {
 public:
  // Throws UsageError for a bad grid, std::invalid_argument when energy is off.
  EnergyCode(const RbfGrid& grid, double half_length, double gravity);
  int dim() const { return code_.units(); }
  // Throws std::invalid_argument on a wrong output size.
  void features(std::span<const double, 4> state, std::span<double> out) const;

 private:
  RbfGrid g_;
  double half_length_;
  double gravity_;
  core::RbfCode code_;
};

}  // namespace cac::tasks
