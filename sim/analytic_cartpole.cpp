// Exact cart-pole dynamics and their explicit Euler, semi-implicit Euler and RK4 integration.
#include "sim/analytic_cartpole.h"

#include <cmath>
#include <numbers>

namespace cac::sim {

namespace {

// Moment of inertia of a uniform rod about its end is 4/3 m l^2 (l the half-length); this is
// the 4/3 of the reference equations and the 3/4 of the prescribed-acceleration equation.
constexpr double kRodInertiaFactor = 4.0 / 3.0;

// One integration step of the second-order system q'' = accel(state) with the input held.
template <typename AccelFn>
CartPoleState integrate(const CartPoleState& s, double h, Integrator integrator, AccelFn accel) {
  switch (integrator) {
    case Integrator::ExplicitEuler: {
      const CartPoleAccel a = accel(s);
      return {s.x + h * s.x_dot, s.x_dot + h * a.x_ddot, s.theta + h * s.theta_dot,
              s.theta_dot + h * a.theta_ddot};
    }
    case Integrator::SemiImplicitEuler: {
      // Velocities first, positions with the new velocities: the order Bullet's Featherstone
      // integrator and Gymnasium's "semi-implicit euler" use.
      const CartPoleAccel a = accel(s);
      CartPoleState n = s;
      n.x_dot = s.x_dot + h * a.x_ddot;
      n.x = s.x + h * n.x_dot;
      n.theta_dot = s.theta_dot + h * a.theta_ddot;
      n.theta = s.theta + h * n.theta_dot;
      return n;
    }
    case Integrator::RK4: {
      const auto offset = [](const CartPoleState& b, const CartPoleState& d, const CartPoleAccel& a,
                             double k) {
        return CartPoleState{b.x + k * d.x_dot, b.x_dot + k * a.x_ddot, b.theta + k * d.theta_dot,
                             b.theta_dot + k * a.theta_ddot};
      };
      const CartPoleAccel a1 = accel(s);
      const CartPoleState s2 = offset(s, s, a1, 0.5 * h);
      const CartPoleAccel a2 = accel(s2);
      const CartPoleState s3 = offset(s, s2, a2, 0.5 * h);
      const CartPoleAccel a3 = accel(s3);
      const CartPoleState s4 = offset(s, s3, a3, h);
      const CartPoleAccel a4 = accel(s4);
      const double w = h / 6.0;
      return {s.x + w * (s.x_dot + 2.0 * s2.x_dot + 2.0 * s3.x_dot + s4.x_dot),
              s.x_dot + w * (a1.x_ddot + 2.0 * a2.x_ddot + 2.0 * a3.x_ddot + a4.x_ddot),
              s.theta + w * (s.theta_dot + 2.0 * s2.theta_dot + 2.0 * s3.theta_dot + s4.theta_dot),
              s.theta_dot +
                  w * (a1.theta_ddot + 2.0 * a2.theta_ddot + 2.0 * a3.theta_ddot + a4.theta_ddot)};
    }
  }
  return s;  // unreachable: every enumerator is handled above
}

}  // namespace

CartPoleAccel accel_under_force(const CartPoleState& s, const CartPoleParams& p, double force_N) {
  const double total_mass = p.cart_mass + p.pole_mass;
  const double ml = p.pole_mass * p.pole_half_length;
  const double sin_t = std::sin(s.theta);
  const double cos_t = std::cos(s.theta);
  const double temp =
      (force_N - p.cart_friction * s.x_dot + ml * s.theta_dot * s.theta_dot * sin_t) / total_mass;
  const double theta_ddot =
      (p.gravity * sin_t - cos_t * temp - p.pole_friction * s.theta_dot / ml) /
      (p.pole_half_length * (kRodInertiaFactor - p.pole_mass * cos_t * cos_t / total_mass));
  return {temp - ml * theta_ddot * cos_t / total_mass, theta_ddot};
}

CartPoleAccel accel_prescribed(const CartPoleState& s, const CartPoleParams& p, double accel_mps2) {
  const double ml = p.pole_mass * p.pole_half_length;
  const double theta_ddot = (p.gravity * std::sin(s.theta) - accel_mps2 * std::cos(s.theta) -
                             p.pole_friction * s.theta_dot / ml) /
                            (kRodInertiaFactor * p.pole_half_length);
  return {accel_mps2, theta_ddot};
}

double force_for_acceleration(const CartPoleState& s, const CartPoleParams& p, double accel_mps2) {
  const double total_mass = p.cart_mass + p.pole_mass;
  const double ml = p.pole_mass * p.pole_half_length;
  const double theta_ddot = accel_prescribed(s, p, accel_mps2).theta_ddot;
  return total_mass * accel_mps2 + ml * std::cos(s.theta) * theta_ddot -
         ml * std::sin(s.theta) * s.theta_dot * s.theta_dot + p.cart_friction * s.x_dot;
}

double total_energy(const CartPoleState& s, const CartPoleParams& p) {
  const double total_mass = p.cart_mass + p.pole_mass;
  const double ml = p.pole_mass * p.pole_half_length;
  const double kinetic =
      0.5 * total_mass * s.x_dot * s.x_dot + ml * std::cos(s.theta) * s.x_dot * s.theta_dot +
      0.5 * kRodInertiaFactor * ml * p.pole_half_length * s.theta_dot * s.theta_dot;
  return kinetic + ml * p.gravity * std::cos(s.theta);
}

double horizontal_momentum(const CartPoleState& s, const CartPoleParams& p) {
  return (p.cart_mass + p.pole_mass) * s.x_dot +
         p.pole_mass * p.pole_half_length * s.theta_dot * std::cos(s.theta);
}

double hanging_period(const CartPoleParams& p) {
  return 2.0 * std::numbers::pi * std::sqrt(kRodInertiaFactor * p.pole_half_length / p.gravity);
}

AnalyticCartPole::AnalyticCartPole(const CartPoleParams& params, Integrator integrator)
    : params_(params), integrator_(integrator) {
  params_.validate();
}

void AnalyticCartPole::step_force(double force_N, double h_s) {
  state_ = integrate(state_, h_s, integrator_, [this, force_N](const CartPoleState& s) {
    return accel_under_force(s, params_, force_N);
  });
}

void AnalyticCartPole::step_acceleration(double accel_mps2, double h_s) {
  state_ = integrate(state_, h_s, integrator_, [this, accel_mps2](const CartPoleState& s) {
    return accel_prescribed(s, params_, accel_mps2);
  });
}

}  // namespace cac::sim
