// Tests of BulletCartPole::carry/resume and sim/compact_bullet_cartpole.cpp: several cart-poles
// stepped in turn on one multibody are, step by step and bit for bit, separate BulletCartPoles
// (force and acceleration actuation, substeps, friction, resets, threads, task switches).
#include "cac/sim/compact_bullet_cartpole.h"

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/rng.h"
#include "cac/sim/bullet_cartpole.h"
#include "cac/sim/cartpole_engine.h"

namespace cac::sim {
namespace {

constexpr double kStep = 0.01;  // [s]
constexpr int kEnvs = 4;
constexpr int kSteps = 400;      // long enough for the pole to swing through full turns
constexpr int kResetEvery = 97;  // each environment restarts now and then, out of phase

bool same_bits(const CartPoleState& a, const CartPoleState& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Environment k's start and its restarts: a random state, up to 3 rad and 4 rad/s.
CartPoleState random_state(Rng& rng) {
  return {rng.uniform(-1.0, 1.0), rng.uniform(-2.0, 2.0), rng.uniform(-3.0, 3.0),
          rng.uniform(-4.0, 4.0)};
}

// Odd environments are accelerated, even ones pushed: both paths through the same multibody.
void step(CartPoleEngine& e, int k, double u) {
  if (k % 2 == 1) {
    e.step_acceleration(u, kStep);
  } else {
    e.step_force(u, kStep);
  }
}

struct Case {
  const char* name;
  CartPoleParams params;
  BulletOptions options;
};

std::vector<Case> cases() {
  CartPoleParams friction;
  friction.cart_friction = 0.3;
  friction.pole_friction = 0.02;
  CartPoleParams heavy;
  heavy.pole_mass = 0.7;
  heavy.pole_half_length = 0.8;
  BulletOptions three;
  three.substeps = 3;
  return {{"default", {}, {}},
          {"friction", friction, {}},
          {"substeps 3", heavy, three},
          {"friction, substeps 3", friction, three}};
}

TEST(BulletCarry, StatesSteppedInTurnOnOneMultibodyMatchSeparateOnes) {
  for (const Case& c : cases()) {
    BulletCartPole shared(c.params, c.options);
    std::vector<BulletCartPole> own;
    std::vector<BulletCarry> carry(kEnvs);
    Rng rng(11);
    for (int k = 0; k < kEnvs; ++k) {
      own.emplace_back(c.params, c.options);
      const CartPoleState s = random_state(rng);
      own[k].reset(s);
      shared.reset(s);
      carry[k] = shared.carry();
    }
    for (int i = 1; i <= kSteps; ++i) {
      for (int k = 0; k < kEnvs; ++k) {
        if ((i + 23 * k) % kResetEvery == 0) {
          const CartPoleState s = random_state(rng);
          own[k].reset(s);
          shared.reset(s);
          carry[k] = shared.carry();
          continue;
        }
        const double u = rng.uniform(-10.0, 10.0);
        step(own[k], k, u);
        shared.resume(carry[k]);
        step(shared, k, u);
        carry[k] = shared.carry();
        ASSERT_TRUE(same_bits(own[k].state(), carry[k].state))
            << c.name << ": environment " << k << ", step " << i;
      }
    }
  }
}

// kEnvs engines of each kind, stepped in turn by `run(i, k, fn)` (which may hop threads).
template <class Run>
void expect_compact_matches_own(const Case& c, Run run) {
  std::vector<std::unique_ptr<CartPoleEngine>> own;
  std::vector<std::unique_ptr<CartPoleEngine>> compact;
  Rng rng(5);
  for (int k = 0; k < kEnvs; ++k) {
    own.push_back(std::make_unique<BulletCartPole>(c.params, c.options));
    compact.push_back(std::make_unique<CompactBulletCartPole>(c.params, c.options));
    const CartPoleState s = random_state(rng);
    own[k]->reset(s);
    compact[k]->reset(s);
  }
  for (int i = 1; i <= kSteps; ++i) {
    std::vector<double> u(kEnvs);
    for (double& v : u) v = rng.uniform(-10.0, 10.0);
    run(i, [&](int k) {
      step(*own[k], k, u[k]);
      step(*compact[k], k, u[k]);
    });
    for (int k = 0; k < kEnvs; ++k) {
      ASSERT_TRUE(same_bits(own[k]->state(), compact[k]->state()))
          << c.name << ": environment " << k << ", step " << i;
    }
  }
}

TEST(CompactBulletCartPole, MatchesOwnMultibodiesBitForBit) {
  for (const Case& c : cases()) {
    expect_compact_matches_own(c, [](int, const auto& fn) {
      for (int k = 0; k < kEnvs; ++k) fn(k);
    });
  }
}

// Each environment on thread (i + k) % 2 at step i: every step on another thread's multibody
// than the last, as a vector env's chunks may fall.
TEST(CompactBulletCartPole, ResultsDoNotDependOnTheThread) {
  const Case c = cases()[3];
  expect_compact_matches_own(c, [](int i, const auto& fn) {
    for (int t = 0; t < 2; ++t) {
      std::thread worker([&] {
        for (int k = 0; k < kEnvs; ++k) {
          if ((i + k) % 2 == t) fn(k);
        }
      });
      worker.join();
    }
  });
}

// Two tasks of other params alternating on one thread: its multibody is rebuilt at each switch,
// and each task still steps as with its own.
TEST(CompactBulletCartPole, TasksAlternatingOnOneThreadMatchOwnMultibodies) {
  const std::vector<Case> all = cases();
  Rng rng(3);
  std::vector<BulletCartPole> own;
  std::vector<CompactBulletCartPole> compact;
  for (const Case& c : all) {
    own.emplace_back(c.params, c.options);
    compact.emplace_back(c.params, c.options);
    const CartPoleState s = random_state(rng);
    own.back().reset(s);
    compact.back().reset(s);
  }
  for (int i = 1; i <= kSteps / 4; ++i) {
    for (std::size_t t = 0; t < all.size(); ++t) {
      const double u = rng.uniform(-10.0, 10.0);
      step(own[t], static_cast<int>(t), u);
      step(compact[t], static_cast<int>(t), u);
      ASSERT_TRUE(same_bits(own[t].state(), compact[t].state())) << all[t].name << ", step " << i;
    }
  }
}

TEST(CompactBulletCartPole, MakeEngineUsesItWhereTheDirectPathServes) {
  const CartPoleParams p;
  const auto shared =
      make_engine(Engine::Bullet, Integrator::SemiImplicitEuler, p, BulletBody::PerThread);
  EXPECT_NE(dynamic_cast<CompactBulletCartPole*>(shared.get()), nullptr);
  const auto rk4 = make_engine(Engine::Bullet, Integrator::RK4, p, BulletBody::PerThread);
  EXPECT_NE(dynamic_cast<BulletCartPole*>(rk4.get()), nullptr) << "RK4 steps through a world";
  const auto own = make_engine(Engine::Bullet, Integrator::SemiImplicitEuler, p);
  EXPECT_NE(dynamic_cast<BulletCartPole*>(own.get()), nullptr);
}

TEST(CompactBulletCartPole, RefusesTheWorldPathAndBadInput) {
  BulletOptions world;
  world.world_step = true;
  EXPECT_THROW(CompactBulletCartPole(CartPoleParams{}, world), std::logic_error);
  BulletOptions motor;
  motor.acceleration = AccelerationMethod::JointMotor;
  EXPECT_THROW(CompactBulletCartPole(CartPoleParams{}, motor), std::logic_error);
  BulletCartPole world_body(CartPoleParams{}, world);
  EXPECT_THROW((void)world_body.carry(), std::logic_error);
  EXPECT_THROW(world_body.resume(BulletCarry{}), std::logic_error);
  BulletOptions zero;
  zero.substeps = 0;
  EXPECT_THROW(CompactBulletCartPole(CartPoleParams{}, zero), UsageError);
  CartPoleParams massless;
  massless.pole_mass = 0.0;
  EXPECT_THROW(CompactBulletCartPole{massless}, UsageError);
}

}  // namespace
}  // namespace cac::sim
