// The exact cart-pole equations of motion (uniform rod, viscous joint friction) and the
// analytic engine that integrates them: the reference the Bullet model is validated against.
#pragma once

#include <span>

#include "cac/sim/cartpole_engine.h"
#include "cac/sim/cartpole_types.h"

namespace cac::sim {

// Second derivatives of the generalized coordinates.
struct CartPoleAccel {
  double x_ddot = 0.0;      // cart acceleration [m/s^2]
  double theta_ddot = 0.0;  // pole angular acceleration [rad/s^2]
};

// Lagrangian of cart + uniform rod (M = cart + pole mass, l = half-length, I_pivot = 4/3 m l^2):
//   M x'' + m l cos(th) th'' - m l sin(th) th'^2 = F - b_c x'
//   m l cos(th) x'' + 4/3 m l^2 th'' - m g l sin(th) = -b_p th'
// solved for (x'', th''). With b_c = b_p = 0 these are the platform notes' reference equations.
CartPoleAccel accel_under_force(const CartPoleState& s, const CartPoleParams& p, double force_N);

// The same system with x'' = a prescribed: th'' = 3/(4l) (g sin(th) - a cos(th) - b_p th'/(m l)).
CartPoleAccel accel_prescribed(const CartPoleState& s, const CartPoleParams& p, double accel_mps2);

// The horizontal force [N] that produces cart acceleration a (inverse dynamics of the first
// equation with th'' from accel_prescribed).
double force_for_acceleration(const CartPoleState& s, const CartPoleParams& p, double accel_mps2);

// Total mechanical energy [J], potential zero at the pivot height.
double total_energy(const CartPoleState& s, const CartPoleParams& p);
// Horizontal momentum M x' + m l th' cos(th) [kg m/s], conserved when F = 0 and b_c = 0.
double horizontal_momentum(const CartPoleState& s, const CartPoleParams& p);

// Small-oscillation period [s] of the hanging pole on a fixed cart: 2 pi sqrt(4l / (3g)).
double hanging_period(const CartPoleParams& p);

// Integrates the exact equations with the chosen integrator. Friction terms are included
// consistently in every integrator (evaluated at each stage's state). No allocation per step.
class AnalyticCartPole final : public CartPoleEngine {
 public:
  explicit AnalyticCartPole(const CartPoleParams& params,
                            Integrator integrator = Integrator::SemiImplicitEuler);

  void reset(const CartPoleState& state) override { state_ = state; }
  void step_force(double force_N, double h_s) override;
  void step_acceleration(double accel_mps2, double h_s) override;
  CartPoleState state() const override { return state_; }
  const CartPoleParams& params() const override { return params_; }
  Integrator integrator() const { return integrator_; }

 private:
  CartPoleParams params_;
  Integrator integrator_;
  CartPoleState state_{};
};

// n cart-poles as arrays (a structure of arrays): entry i of each span is cart-pole i's.
struct CartPoleArrays {
  std::span<double> x;          // [m]
  std::span<double> x_dot;      // [m/s]
  std::span<double> theta;      // [rad]
  std::span<double> theta_dot;  // [rad/s]
};

// Advances every cart-pole of `s` by h_s seconds, cart-pole i under input[i] (a force [N] or a
// cart acceleration [m/s^2], as `actuation` says): one pass with no call per cart-pole, each
// result bit for bit what AnalyticCartPole(p, integrator).step(actuation, input[i], h_s) gives
// from the same state. The spans all have input.size() entries.
void step_analytic(const CartPoleParams& p, Integrator integrator, Actuation actuation, double h_s,
                   const CartPoleArrays& s, std::span<const double> input);

}  // namespace cac::sim
