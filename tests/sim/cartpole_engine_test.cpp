// Tests of sim/cartpole_engine.cpp: engine, integrator and actuation names and messages, and the
// engine factory.
#include "cac/sim/cartpole_engine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "cac/base/error.h"
#include "cac/sim/analytic_cartpole.h"
#include "cac/sim/bullet_cartpole.h"

namespace cac::sim {
namespace {

TEST(Integrator, NamesRoundTrip) {
  for (Integrator i : {Integrator::SemiImplicitEuler, Integrator::ExplicitEuler, Integrator::RK4}) {
    EXPECT_EQ(parse_enum<Integrator>("x", enum_name(i)), i);
  }
  EXPECT_EQ(enum_name(Integrator::SemiImplicitEuler), "semi-implicit");
  EXPECT_THROW(parse_enum<Integrator>("x", "verlet"), UsageError);
  EXPECT_THROW(parse_enum<Integrator>("x", ""), UsageError);
}

// The unknown-name messages are those of the string-typed version (the CLI contract).
TEST(EnumMessages, KeepTheirWording) {
  const auto message = [](auto parse) {
    try {
      parse();
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] { parse_enum<Engine>("task.engine", "ode"); }),
            "task.engine: unknown engine 'ode' (bullet | analytic)");
  EXPECT_EQ(message([] { parse_enum<Integrator>("task.integrator", "verlet"); }),
            "unknown integrator 'verlet' (expected semi-implicit, euler or rk4)");
  EXPECT_EQ(message([] { parse_enum<Actuation>("--actuation", "torque"); }),
            "--actuation: unknown actuation 'torque' (expected force or acceleration)");
  EXPECT_EQ(parse_enum<Engine>("e", "analytic"), Engine::Analytic);
  EXPECT_EQ(parse_enum<Actuation>("a", "acceleration"), Actuation::Acceleration);
}

TEST(CartPoleEngine, StepDispatchesOnTheActuation) {
  const CartPoleParams p;
  AnalyticCartPole a(p), b(p), c(p);
  for (CartPoleEngine* e : {static_cast<CartPoleEngine*>(&a), static_cast<CartPoleEngine*>(&b),
                            static_cast<CartPoleEngine*>(&c)}) {
    e->reset({0.0, 0.0, 0.1, 0.0});
  }
  a.step(Actuation::Force, 3.0, 0.01);
  b.step_force(3.0, 0.01);
  EXPECT_EQ(a.state().x_dot, b.state().x_dot);
  a.step(Actuation::Acceleration, 2.0, 0.01);
  c.step_force(3.0, 0.01);
  c.step_acceleration(2.0, 0.01);
  EXPECT_EQ(a.state().x_dot, c.state().x_dot);
  EXPECT_EQ(a.state().theta, c.state().theta);
}

TEST(CartPoleState, FiniteChecksEveryComponent) {
  EXPECT_TRUE(finite(CartPoleState{1.0, 2.0, 3.0, 4.0}));
  EXPECT_FALSE(finite(CartPoleState{1.0, 2.0, 3.0, std::nan("")}));
  EXPECT_FALSE(finite(CartPoleState{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0}));
}

TEST(MakeEngine, BuildsEachEngine) {
  const CartPoleParams p;
  auto bullet = make_engine(Engine::Bullet, Integrator::SemiImplicitEuler, p);
  EXPECT_NE(dynamic_cast<BulletCartPole*>(bullet.get()), nullptr);
  auto bullet_rk4 = make_engine(Engine::Bullet, Integrator::RK4, p);
  EXPECT_TRUE(dynamic_cast<BulletCartPole&>(*bullet_rk4).options().rk4);
  for (Integrator i : {Integrator::SemiImplicitEuler, Integrator::ExplicitEuler, Integrator::RK4}) {
    auto analytic = make_engine(Engine::Analytic, i, p);
    EXPECT_EQ(dynamic_cast<AnalyticCartPole&>(*analytic).integrator(), i);
  }
}

TEST(MakeEngine, RejectsUnsupportedIntegratorsAndBadParams) {
  const CartPoleParams p;
  EXPECT_THROW(make_engine(Engine::Bullet, Integrator::ExplicitEuler, p), UsageError);
  CartPoleParams bad;
  bad.cart_mass = 0.0;
  EXPECT_THROW(make_engine(Engine::Analytic, Integrator::RK4, bad), UsageError);
}

TEST(MakeEngine, BothEnginesAgreeThroughTheInterface) {
  const CartPoleParams p;
  auto a = make_engine(Engine::Bullet, Integrator::SemiImplicitEuler, p);
  auto b = make_engine(Engine::Analytic, Integrator::SemiImplicitEuler, p);
  for (CartPoleEngine* e : {a.get(), b.get()}) {
    e->reset({0.0, 0.0, 0.2, 0.0});
    for (int i = 0; i < 100; ++i) e->step_force(i % 2 == 0 ? 10.0 : -10.0, 0.02);
  }
  EXPECT_NEAR(a->state().theta, b->state().theta, 1e-9);
  EXPECT_NEAR(a->state().x, b->state().x, 1e-9);
}

}  // namespace
}  // namespace cac::sim
