// Tests of sim/fast_cartpole.h: the polynomial sine and cosine against libm within their stated
// bound, their exact symmetries and special values, and one fast Euler step against
// AnalyticCartPole's within a bound of a few dozen roundings of the terms' magnitudes. Both
// forms of the multiply-add are tested (std::fma is exact in software where the CPU has none).
#include "cac/sim/fast_cartpole.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "cac/base/rng.h"
#include "cac/sim/analytic_cartpole.h"

namespace cac::sim {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon() / 2;  // 2^-53, a unit roundoff

// Distance from libm's value in units in the last place of the exact result (libm's sin and
// cos are within an ulp of it).
double ulps(double fast, double libm) {
  const double ulp = std::nextafter(std::abs(libm), 2.0) - std::abs(libm);
  return std::abs(fast - libm) / std::max(ulp, std::numeric_limits<double>::denorm_min());
}

// The worst distances from libm over a set of angles.
template <bool kFma>
struct Worst {
  double abs = 0.0;
  double worst_ulps = 0.0;
  void check(double t) {
    const fast::SinCos f = fast::sincos<kFma>(t);
    const double s = std::sin(t);
    const double c = std::cos(t);
    abs = std::max({abs, std::abs(f.sin - s), std::abs(f.cos - c)});
    worst_ulps = std::max({worst_ulps, ulps(f.sin, s), ulps(f.cos, c)});
  }
};

// The stated bound (fast_cartpole.h): within 2^-52 of the exact value, and a few ulps: one
// rounding of the reduction (relative to r), under one of the evaluation, libm's own half to
// one: 3 ulps and 2^-51 from libm's value.
template <bool kFma>
void expect_sincos_within_bound() {
  // A dense grid of the angles a cart-pole sees (|theta| <= 10 rad, 4 million of them, every
  // 5e-6 rad), and one over the whole range the polynomial takes (4 million, every 0.5 rad,
  // a step incommensurate with pi/2, so every quadrant and phase comes round).
  Worst<kFma> grid;
  for (long i = -2000000; i <= 2000000; ++i) grid.check(static_cast<double>(i) * 5e-6);
  for (long i = -2000000; i <= 2000000; ++i) {
    grid.check(static_cast<double>(i) * (fast::kSinCosMaxArg / 2000000.0) * 0.999999937);
  }
  // The quadrant boundaries: the 9 doubles around every multiple of pi/4 up to the largest
  // angle (the multiple taken in long double: the double nearest k pi/4 or next to it; at odd
  // k the rounding of k may go either way, at even k the reduction cancels most).
  Worst<kFma> edges;
  constexpr long double kQuarterPi = 3.141592653589793238462643383279502884L / 4;
  const long k_max = static_cast<long>(fast::kSinCosMaxArg / (std::numbers::pi / 4));
  for (long k = -k_max; k <= k_max; ++k) {
    double t = static_cast<double>(static_cast<long double>(k) * kQuarterPi);
    for (int j = 0; j < 4; ++j) t = std::nextafter(t, -fast::kSinCosMaxArg);
    for (int j = 0; j < 9; ++j, t = std::nextafter(t, fast::kSinCosMaxArg)) edges.check(t);
  }
  // Tiny angles, subnormals included: below 2^-27 the series' terms are below half an ulp, so
  // sin t = t and cos t = 1 exactly.
  Worst<kFma> tiny;
  for (double t = std::numeric_limits<double>::denorm_min(); t < 1e-3;
       t = std::max(t * 1.37, std::nextafter(t, 1.0))) {
    tiny.check(t);
    tiny.check(-t);
    if (t < std::ldexp(1.0, -27)) {
      EXPECT_EQ(fast::sincos<kFma>(t).sin, t) << t;
      EXPECT_EQ(fast::sincos<kFma>(-t).sin, -t) << t;
      EXPECT_EQ(fast::sincos<kFma>(t).cos, 1.0) << t;
    }
  }
  for (const Worst<kFma>& w : {grid, edges, tiny}) {
    EXPECT_LE(w.abs, std::ldexp(1.0, -51));
    EXPECT_LE(w.worst_ulps, 3.0);
  }
}

TEST(FastSinCos, WithinTheStatedBoundOfLibm) { expect_sincos_within_bound<false>(); }
TEST(FastSinCos, WithinTheStatedBoundOfLibmWithFusedMultiplyAdds) {
  expect_sincos_within_bound<true>();
}

template <bool kFma>
void expect_symmetries() {
  Rng rng(7);
  for (int j = 0; j < 100000; ++j) {
    const double t = rng.uniform(-1000.0, 1000.0);
    const fast::SinCos a = fast::sincos<kFma>(t);
    const fast::SinCos b = fast::sincos<kFma>(-t);
    EXPECT_EQ(b.sin, -a.sin) << t;
    EXPECT_EQ(b.cos, a.cos) << t;
  }
  const fast::SinCos zero = fast::sincos<kFma>(0.0);
  EXPECT_EQ(zero.sin, 0.0);
  EXPECT_EQ(zero.cos, 1.0);
  EXPECT_EQ(fast::sincos<kFma>(1e-300).sin, 1e-300);  // sin t = t below an ulp's reach
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    EXPECT_TRUE(std::isnan(fast::sincos<kFma>(bad).sin));
    EXPECT_TRUE(std::isnan(fast::sincos<kFma>(bad).cos));
  }
}

TEST(FastSinCos, OddSineEvenCosineAndSpecialValues) {
  expect_symmetries<false>();
  expect_symmetries<true>();
}

// One fast step against the exact engine's: the two differ by the roundings of each
// (a few dozen, each within a unit roundoff of the magnitude of the terms it combines) and the
// sine's 2^-51, so |difference| <= 64 eps (|value| + h |increment|) bounds every component.
template <bool kFma>
void expect_step_within_bound(Integrator integrator, Actuation actuation, double friction) {
  CartPoleParams p;
  p.cart_friction = friction;
  p.pole_friction = friction * 0.05;
  const fast::Coefficients k = fast::Coefficients::of(p);
  const double total = p.cart_mass + p.pole_mass;
  const double ml = p.pole_mass * p.pole_half_length;
  const double den_min = p.pole_half_length * (4.0 / 3.0 - p.pole_mass / total);
  Rng rng(99);
  for (int j = 0; j < 20000; ++j) {
    const CartPoleState s{rng.uniform(-3, 3), rng.uniform(-5, 5), rng.uniform(-40, 40),
                          rng.uniform(-12, 12)};
    const double u = rng.uniform(-20, 20);
    const double h = j % 2 == 0 ? 0.02 : 0.005;
    AnalyticCartPole exact(p, integrator);
    exact.reset(s);
    exact.step(actuation, u, h);
    const CartPoleState e = exact.state();
    const fast::SinCos sc = fast::sincos<kFma>(s.theta);
    const bool force = actuation == Actuation::Force;
    const CartPoleAccel a = force ? fast::accel_force<kFma>(k, s.x_dot, s.theta_dot, u, sc)
                                  : fast::accel_prescribed<kFma>(k, s.theta_dot, u, sc);
    const CartPoleState f = integrator == Integrator::SemiImplicitEuler
                                ? fast::euler<kFma, true>(s, h, a)
                                : fast::euler<kFma, false>(s, h, a);
    // Bounds of the magnitudes of the acceleration's terms (|sin|, |cos| <= 1).
    const double terms_temp =
        (std::abs(u) + p.cart_friction * std::abs(s.x_dot) + ml * s.theta_dot * s.theta_dot) /
        total;
    const double friction_term = p.pole_friction * std::abs(s.theta_dot) / ml;
    const double a_theta =
        force ? (p.gravity + terms_temp + friction_term) / den_min
              : (p.gravity + std::abs(u) + friction_term) / (4.0 / 3.0 * p.pole_half_length);
    const double a_x = force ? terms_temp + ml / total * a_theta : std::abs(u);
    const double v_x = std::abs(s.x_dot) + h * a_x;
    const double v_theta = std::abs(s.theta_dot) + h * a_theta;
    const double bound = 64 * kEps;
    EXPECT_LE(std::abs(f.x_dot - e.x_dot), bound * v_x) << j;
    EXPECT_LE(std::abs(f.theta_dot - e.theta_dot), bound * v_theta) << j;
    EXPECT_LE(std::abs(f.x - e.x), bound * (std::abs(s.x) + h * v_x)) << j;
    EXPECT_LE(std::abs(f.theta - e.theta), bound * (std::abs(s.theta) + h * v_theta)) << j;
  }
}

TEST(FastStep, WithinRoundingOfTheExactEulerSteps) {
  for (const Integrator i : {Integrator::SemiImplicitEuler, Integrator::ExplicitEuler}) {
    for (const Actuation a : {Actuation::Force, Actuation::Acceleration}) {
      for (const double friction : {0.0, 0.4}) {
        expect_step_within_bound<false>(i, a, friction);
        expect_step_within_bound<true>(i, a, friction);
      }
    }
  }
}

}  // namespace
}  // namespace cac::sim
