// Tests of sim/analytic_cartpole.cpp: the equations' signs and special cases, the inverse
// dynamics, each integrator's update rule and order.
#include "cac/sim/analytic_cartpole.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/rng.h"

namespace cac::sim {
namespace {

constexpr double kRoundoff = 1e-12;

TEST(AnalyticEquations, UprightAtRestIsAnEquilibrium) {
  const CartPoleAccel a = accel_under_force({}, CartPoleParams{}, 0.0);
  EXPECT_EQ(a.x_ddot, 0.0);
  EXPECT_EQ(a.theta_ddot, 0.0);
}

TEST(AnalyticEquations, SignConventions) {
  const CartPoleParams p;
  // A pole leaning toward +x falls further toward +x and pushes the cart back.
  const CartPoleAccel lean = accel_under_force({0.0, 0.0, 0.1, 0.0}, p, 0.0);
  EXPECT_GT(lean.theta_ddot, 0.0);
  EXPECT_LT(lean.x_ddot, 0.0);
  // A push toward +x accelerates the cart toward +x and tips the pole back (theta'' < 0).
  const CartPoleAccel push = accel_under_force({}, p, 10.0);
  EXPECT_GT(push.x_ddot, 0.0);
  EXPECT_LT(push.theta_ddot, 0.0);
}

TEST(AnalyticEquations, MatchesTheGymnasiumFormulaWithoutFriction) {
  const CartPoleParams p;
  const CartPoleState s{0.3, -0.7, 0.4, 1.3};
  const double force = 3.0;
  const double total = p.cart_mass + p.pole_mass;
  const double ml = p.pole_mass * p.pole_half_length;
  const double temp = (force + ml * s.theta_dot * s.theta_dot * std::sin(s.theta)) / total;
  const double theta_acc =
      (p.gravity * std::sin(s.theta) - std::cos(s.theta) * temp) /
      (p.pole_half_length * (4.0 / 3.0 - p.pole_mass * std::pow(std::cos(s.theta), 2) / total));
  const double x_acc = temp - ml * theta_acc * std::cos(s.theta) / total;
  const CartPoleAccel a = accel_under_force(s, p, force);
  EXPECT_NEAR(a.theta_ddot, theta_acc, kRoundoff);
  EXPECT_NEAR(a.x_ddot, x_acc, kRoundoff);
}

TEST(AnalyticEquations, InverseDynamicsReproducesTheCommandedAcceleration) {
  CartPoleParams p;
  p.cart_friction = 0.3;
  p.pole_friction = 0.02;
  for (double theta : {-2.0, -0.3, 0.0, 0.5, 3.0}) {
    const CartPoleState s{0.1, 0.4, theta, -1.1};
    for (double a : {-7.0, 0.0, 2.5}) {
      const CartPoleAccel got = accel_under_force(s, p, force_for_acceleration(s, p, a));
      EXPECT_NEAR(got.x_ddot, a, kRoundoff);
      EXPECT_NEAR(got.theta_ddot, accel_prescribed(s, p, a).theta_ddot, kRoundoff);
    }
  }
}

TEST(AnalyticEquations, PrescribedAccelerationPoleEquation) {
  const CartPoleParams p;
  const CartPoleState s{0.0, 0.0, 0.3, 0.0};
  const double a = 2.0;
  const CartPoleAccel got = accel_prescribed(s, p, a);
  EXPECT_EQ(got.x_ddot, a);
  EXPECT_NEAR(got.theta_ddot,
              3.0 / (4.0 * p.pole_half_length) * (p.gravity * std::sin(0.3) - a * std::cos(0.3)),
              kRoundoff);
}

TEST(AnalyticEquations, FrictionOpposesMotion) {
  CartPoleParams p;
  p.cart_friction = 1.0;
  p.pole_friction = 0.05;
  const CartPoleParams frictionless;
  const CartPoleState moving{0.0, 2.0, std::numbers::pi, 3.0};  // hanging, so no gravity torque
  const CartPoleAccel with = accel_prescribed(moving, p, 0.0);
  const CartPoleAccel without = accel_prescribed(moving, frictionless, 0.0);
  EXPECT_LT(with.theta_ddot, without.theta_ddot);
}

TEST(AnalyticEquations, InvariantsAndPeriod) {
  const CartPoleParams p;
  const double mgl = p.pole_mass * p.gravity * p.pole_half_length;
  EXPECT_NEAR(total_energy({}, p), mgl, kRoundoff);
  EXPECT_NEAR(total_energy({0.0, 0.0, std::numbers::pi, 0.0}, p), -mgl, kRoundoff);
  EXPECT_NEAR(horizontal_momentum({0.0, 2.0, 0.0, 1.0}, p),
              1.1 * 2.0 + p.pole_mass * p.pole_half_length * 1.0, kRoundoff);
  EXPECT_NEAR(hanging_period(p), 2.0 * std::numbers::pi * std::sqrt(4.0 * 0.5 / (3.0 * 9.8)),
              kRoundoff);
}

TEST(AnalyticCartPole, EulerVariantsFollowTheirUpdateRules) {
  const CartPoleParams p;
  const CartPoleState s0{0.1, 0.2, 0.3, 0.4};
  const double f = 1.5;
  const double h = 0.02;
  const CartPoleAccel a = accel_under_force(s0, p, f);

  AnalyticCartPole euler(p, Integrator::ExplicitEuler);
  euler.reset(s0);
  euler.step_force(f, h);
  const CartPoleState e = euler.state();
  EXPECT_EQ(e.x, s0.x + h * s0.x_dot);
  EXPECT_EQ(e.x_dot, s0.x_dot + h * a.x_ddot);
  EXPECT_EQ(e.theta, s0.theta + h * s0.theta_dot);
  EXPECT_EQ(e.theta_dot, s0.theta_dot + h * a.theta_ddot);

  AnalyticCartPole semi(p, Integrator::SemiImplicitEuler);
  semi.reset(s0);
  semi.step_force(f, h);
  const CartPoleState si = semi.state();
  EXPECT_EQ(si.x_dot, s0.x_dot + h * a.x_ddot);
  EXPECT_EQ(si.x, s0.x + h * si.x_dot);
  EXPECT_EQ(si.theta_dot, s0.theta_dot + h * a.theta_ddot);
  EXPECT_EQ(si.theta, s0.theta + h * si.theta_dot);
}

// Final-time theta error of a free swing against a fine RK4 run.
double theta_error(Integrator integrator, double h) {
  const CartPoleParams p;
  const CartPoleState s0{0.0, 0.3, 2.0, 1.0};
  constexpr double kSeconds = 1.0;
  constexpr double kRefStep = 1e-4;
  AnalyticCartPole ref(p, Integrator::RK4);
  ref.reset(s0);
  for (int i = 0; i < static_cast<int>(std::lround(kSeconds / kRefStep)); ++i) {
    ref.step_force(0.0, kRefStep);
  }
  AnalyticCartPole e(p, integrator);
  e.reset(s0);
  for (int i = 0; i < static_cast<int>(std::lround(kSeconds / h)); ++i) e.step_force(0.0, h);
  return std::abs(e.state().theta - ref.state().theta);
}

TEST(AnalyticCartPole, ConvergenceOrders) {
  // Halving the step divides the error by 2^order.
  const double h = 0.01;
  EXPECT_NEAR(std::log2(theta_error(Integrator::ExplicitEuler, h) /
                        theta_error(Integrator::ExplicitEuler, h / 2)),
              1.0, 0.2);
  EXPECT_NEAR(std::log2(theta_error(Integrator::SemiImplicitEuler, h) /
                        theta_error(Integrator::SemiImplicitEuler, h / 2)),
              1.0, 0.2);
  EXPECT_NEAR(std::log2(theta_error(Integrator::RK4, h) / theta_error(Integrator::RK4, h / 2)), 4.0,
              0.3);
}

TEST(AnalyticCartPole, ExplicitEulerGainsEnergySemiImplicitLoses) {
  // Explicit Euler spirals outward on oscillators; semi-implicit Euler loses energy here.
  const CartPoleParams p;
  const CartPoleState s0{0.0, 0.0, 1.0, 0.0};
  const double e0 = total_energy(s0, p);
  AnalyticCartPole euler(p, Integrator::ExplicitEuler);
  AnalyticCartPole semi(p, Integrator::SemiImplicitEuler);
  euler.reset(s0);
  semi.reset(s0);
  for (int i = 0; i < 1000; ++i) {
    euler.step_force(0.0, 0.01);
    semi.step_force(0.0, 0.01);
  }
  EXPECT_GT(total_energy(euler.state(), p), e0);
  EXPECT_LT(total_energy(semi.state(), p), e0);
}

TEST(AnalyticCartPole, RejectsInvalidParams) {
  CartPoleParams p;
  p.pole_mass = -1.0;
  EXPECT_THROW(AnalyticCartPole(p, Integrator::RK4), UsageError);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// step_analytic over arrays against one AnalyticCartPole per entry: every integrator and
// actuation, with friction, substeps of different inputs, states far from upright and full
// turns; every value bit for bit.
TEST(StepAnalytic, EqualsTheScalarEngineBitForBit) {
  CartPoleParams p;
  p.cart_friction = 0.1;
  p.pole_friction = 0.02;
  constexpr std::size_t kN = 37;
  for (const auto integrator :
       {Integrator::SemiImplicitEuler, Integrator::ExplicitEuler, Integrator::RK4}) {
    for (const auto actuation : {Actuation::Force, Actuation::Acceleration}) {
      Rng rng(11);
      std::vector<double> x(kN), x_dot(kN), theta(kN), theta_dot(kN), input(kN);
      std::vector<AnalyticCartPole> scalar;
      for (std::size_t i = 0; i < kN; ++i) {
        const CartPoleState s{rng.uniform(-2, 2), rng.uniform(-3, 3), rng.uniform(-20, 20),
                              rng.uniform(-10, 10)};
        x[i] = s.x;
        x_dot[i] = s.x_dot;
        theta[i] = s.theta;
        theta_dot[i] = s.theta_dot;
        scalar.emplace_back(p, integrator);
        scalar.back().reset(s);
      }
      const CartPoleArrays arrays{x, x_dot, theta, theta_dot};
      for (int step = 0; step < 200; ++step) {
        for (double& u : input) u = rng.uniform(-15, 15);
        step_analytic(p, integrator, actuation, 0.01, arrays, input);
        for (std::size_t i = 0; i < kN; ++i) {
          scalar[i].step(actuation, input[i], 0.01);
          const CartPoleState s = scalar[i].state();
          ASSERT_TRUE(same_bits(x[i], s.x) && same_bits(x_dot[i], s.x_dot) &&
                      same_bits(theta[i], s.theta) && same_bits(theta_dot[i], s.theta_dot))
              << "entry " << i << " step " << step;
        }
      }
    }
  }
}

}  // namespace
}  // namespace cac::sim
