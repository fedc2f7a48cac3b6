// Exact cart-pole dynamics and their explicit Euler, semi-implicit Euler and RK4 integration.
#include "cac/sim/analytic_cartpole.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cac::sim {

namespace {

// Moment of inertia of a uniform rod about its end is 4/3 m l^2 (l the half-length); this is
// the 4/3 of the reference equations and the 3/4 of the prescribed-acceleration equation.
constexpr double kRodInertiaFactor = 4.0 / 3.0;

// The accelerations of the state under a force or a prescribed cart acceleration, given the
// sine and cosine of its angle: the arithmetic of accel_under_force and accel_prescribed, shared
// with step_analytic's vector pass (which takes the sines and cosines first).
inline CartPoleAccel force_accel(const CartPoleState& s, const CartPoleParams& p, double force_N,
                                 double sin_t, double cos_t) {
  const double total_mass = p.cart_mass + p.pole_mass;
  const double ml = p.pole_mass * p.pole_half_length;
  const double temp =
      (force_N - p.cart_friction * s.x_dot + ml * s.theta_dot * s.theta_dot * sin_t) / total_mass;
  const double theta_ddot =
      (p.gravity * sin_t - cos_t * temp - p.pole_friction * s.theta_dot / ml) /
      (p.pole_half_length * (kRodInertiaFactor - p.pole_mass * cos_t * cos_t / total_mass));
  return {temp - ml * theta_ddot * cos_t / total_mass, theta_ddot};
}

inline CartPoleAccel prescribed_accel(const CartPoleState& s, const CartPoleParams& p,
                                      double accel_mps2, double sin_t, double cos_t) {
  const double ml = p.pole_mass * p.pole_half_length;
  const double theta_ddot =
      (p.gravity * sin_t - accel_mps2 * cos_t - p.pole_friction * s.theta_dot / ml) /
      (kRodInertiaFactor * p.pole_half_length);
  return {accel_mps2, theta_ddot};
}

// One Euler step (explicit or semi-implicit) of the state with acceleration a held.
template <Integrator kIntegrator>
CartPoleState euler_step(const CartPoleState& s, double h, const CartPoleAccel& a) {
  if constexpr (kIntegrator == Integrator::ExplicitEuler) {
    return {s.x + h * s.x_dot, s.x_dot + h * a.x_ddot, s.theta + h * s.theta_dot,
            s.theta_dot + h * a.theta_ddot};
  } else {
    // Velocities first, positions with the new velocities: the order Bullet's Featherstone
    // integrator and Gymnasium's "semi-implicit euler" use.
    CartPoleState n = s;
    n.x_dot = s.x_dot + h * a.x_ddot;
    n.x = s.x + h * n.x_dot;
    n.theta_dot = s.theta_dot + h * a.theta_ddot;
    n.theta = s.theta + h * n.theta_dot;
    return n;
  }
}

// One integration step of the second-order system q'' = accel(state) with the input held.
template <Integrator kIntegrator, typename AccelFn>
CartPoleState integrate_with(const CartPoleState& s, double h, AccelFn accel) {
  if constexpr (kIntegrator != Integrator::RK4) {
    return euler_step<kIntegrator>(s, h, accel(s));
  } else {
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

template <typename AccelFn>
CartPoleState integrate(const CartPoleState& s, double h, Integrator integrator, AccelFn accel) {
  switch (integrator) {
    case Integrator::ExplicitEuler:
      return integrate_with<Integrator::ExplicitEuler>(s, h, accel);
    case Integrator::SemiImplicitEuler:
      return integrate_with<Integrator::SemiImplicitEuler>(s, h, accel);
    case Integrator::RK4:
      return integrate_with<Integrator::RK4>(s, h, accel);
  }
  return s;  // unreachable: every enumerator is handled above
}

CartPoleState load(const CartPoleArrays& s, std::size_t i) {
  return {s.x[i], s.x_dot[i], s.theta[i], s.theta_dot[i]};
}
void store(const CartPoleArrays& s, std::size_t i, const CartPoleState& v) {
  s.x[i] = v.x;
  s.x_dot[i] = v.x_dot;
  s.theta[i] = v.theta;
  s.theta_dot[i] = v.theta_dot;
}

// Cart-poles per block of step_analytic's two passes: the sines and cosines of a block stay in
// the first-level cache between them.
constexpr std::size_t kBlock = 256;

// The arithmetic pass of an Euler step over m cart-poles whose sines and cosines are known: no
// call inside, so the compiler vectorizes it (restrict parameters and the parameters by value:
// nothing aliases). The same operations as the scalar engine's, so the same bits.
template <Integrator kIntegrator, bool kForce>
void euler_pass(const CartPoleParams p, double h, std::size_t m, double* __restrict x,
                double* __restrict x_dot, double* __restrict theta, double* __restrict theta_dot,
                const double* __restrict input, const double* __restrict sin_t,
                const double* __restrict cos_t) {
  for (std::size_t i = 0; i < m; ++i) {
    const CartPoleState st{x[i], x_dot[i], theta[i], theta_dot[i]};
    const CartPoleAccel a = kForce ? force_accel(st, p, input[i], sin_t[i], cos_t[i])
                                   : prescribed_accel(st, p, input[i], sin_t[i], cos_t[i]);
    const CartPoleState n = euler_step<kIntegrator>(st, h, a);
    x[i] = n.x;
    x_dot[i] = n.x_dot;
    theta[i] = n.theta;
    theta_dot[i] = n.theta_dot;
  }
}

// step_analytic for one integrator and one kind of input. The Euler steps take two passes per
// block: the sines and cosines (libm, one call each per cart-pole), then euler_pass. RK4 needs
// the sines of intermediate states: one cart-pole at a time.
template <Integrator kIntegrator, bool kForce>
void step_all(const CartPoleParams& p, double h, const CartPoleArrays& s,
              std::span<const double> input) {
  if constexpr (kIntegrator == Integrator::RK4) {
    for (std::size_t i = 0; i < input.size(); ++i) {
      const double u = input[i];
      store(s, i, integrate_with<kIntegrator>(load(s, i), h, [&p, u](const CartPoleState& st) {
              return kForce ? accel_under_force(st, p, u) : accel_prescribed(st, p, u);
            }));
    }
  } else {
    double sin_t[kBlock];
    double cos_t[kBlock];
    for (std::size_t b = 0; b < input.size(); b += kBlock) {
      const std::size_t m = std::min(kBlock, input.size() - b);
      for (std::size_t i = 0; i < m; ++i) {
        sin_t[i] = std::sin(s.theta[b + i]);
        cos_t[i] = std::cos(s.theta[b + i]);
      }
      euler_pass<kIntegrator, kForce>(p, h, m, &s.x[b], &s.x_dot[b], &s.theta[b], &s.theta_dot[b],
                                      &input[b], sin_t, cos_t);
    }
  }
}

template <bool kForce>
void step_all(const CartPoleParams& p, Integrator integrator, double h, const CartPoleArrays& s,
              std::span<const double> input) {
  switch (integrator) {
    case Integrator::ExplicitEuler:
      return step_all<Integrator::ExplicitEuler, kForce>(p, h, s, input);
    case Integrator::SemiImplicitEuler:
      return step_all<Integrator::SemiImplicitEuler, kForce>(p, h, s, input);
    case Integrator::RK4:
      return step_all<Integrator::RK4, kForce>(p, h, s, input);
  }
}

}  // namespace

CartPoleAccel accel_under_force(const CartPoleState& s, const CartPoleParams& p, double force_N) {
  return force_accel(s, p, force_N, std::sin(s.theta), std::cos(s.theta));
}

CartPoleAccel accel_prescribed(const CartPoleState& s, const CartPoleParams& p, double accel_mps2) {
  return prescribed_accel(s, p, accel_mps2, std::sin(s.theta), std::cos(s.theta));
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

void step_analytic(const CartPoleParams& p, Integrator integrator, Actuation actuation, double h_s,
                   const CartPoleArrays& s, std::span<const double> input) {
  if (actuation == Actuation::Force) {
    step_all<true>(p, integrator, h_s, s, input);
  } else {
    step_all<false>(p, integrator, h_s, s, input);
  }
}

}  // namespace cac::sim
