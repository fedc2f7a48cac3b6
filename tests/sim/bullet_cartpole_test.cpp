// Tests of sim/bullet_cartpole.cpp: conventions, determinism (trajectory hash), substeps,
// reset, and the options it rejects. The physics cases are in validation_test.cpp.
#include "cac/sim/bullet_cartpole.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <utility>

#include <sys/resource.h>

#include <cstdio>
#include <memory>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/rng.h"
#include "cac/sim/analytic_cartpole.h"

namespace cac::sim {
namespace {

// FNV-1a over the bit patterns of the states: equal hashes mean bit-identical trajectories.
std::uint64_t trajectory_hash(CartPoleEngine& engine, bool acceleration) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  const auto mix = [&h](double v) {
    unsigned char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) {
      h ^= b;
      h *= 0x100000001B3ULL;
    }
  };
  engine.reset({0.05, -0.1, 0.2, 0.3});
  Rng rng(7);
  constexpr int kSteps = 500;
  for (int i = 0; i < kSteps; ++i) {
    const double u = rng.uniform(-10.0, 10.0);
    if (acceleration) {
      engine.step_acceleration(u, 0.01);
    } else {
      engine.step_force(u, 0.01);
    }
    const CartPoleState s = engine.state();
    mix(s.x);
    mix(s.x_dot);
    mix(s.theta);
    mix(s.theta_dot);
  }
  return h;
}

TEST(BulletCartPole, StartsAtRestUpright) {
  const BulletCartPole b{CartPoleParams{}};
  const CartPoleState s = b.state();
  EXPECT_EQ(s.x, 0.0);
  EXPECT_EQ(s.x_dot, 0.0);
  EXPECT_EQ(s.theta, 0.0);
  EXPECT_EQ(s.theta_dot, 0.0);
}

TEST(BulletCartPole, PositiveThetaFallsTowardPlusX) {
  BulletCartPole b{CartPoleParams{}};
  b.reset({0.0, 0.0, 0.05, 0.0});
  for (int i = 0; i < 20; ++i) b.step_force(0.0, 0.01);
  EXPECT_GT(b.state().theta, 0.05);
  EXPECT_LT(b.state().x, 0.0);  // the reaction pushes the cart the other way
}

TEST(BulletCartPole, PositiveForcePushesCartTowardPlusX) {
  BulletCartPole b{CartPoleParams{}};
  b.step_force(10.0, 0.01);
  EXPECT_GT(b.state().x_dot, 0.0);
  EXPECT_GT(b.state().x, 0.0);
  EXPECT_LT(b.state().theta_dot, 0.0);
}

TEST(BulletCartPole, DeterministicAcrossResetsAndInstances) {
  for (bool accel : {false, true}) {
    for (auto method : {AccelerationMethod::InverseDynamics, AccelerationMethod::JointMotor}) {
      BulletOptions o;
      o.acceleration = method;
      BulletCartPole a(CartPoleParams{}, o);
      const std::uint64_t first = trajectory_hash(a, accel);
      EXPECT_EQ(trajectory_hash(a, accel), first) << "after reset";
      BulletCartPole b(CartPoleParams{}, o);
      EXPECT_EQ(trajectory_hash(b, accel), first) << "fresh instance";
    }
  }
  BulletOptions rk4;
  rk4.rk4 = true;
  BulletCartPole c(CartPoleParams{}, rk4);
  const std::uint64_t first = trajectory_hash(c, false);
  EXPECT_EQ(trajectory_hash(c, false), first);
}

TEST(BulletCartPole, DirectStepIsBitIdenticalToTheWorldStep) {
  BulletOptions world_opt;
  world_opt.world_step = true;
  CartPoleParams p;
  p.cart_friction = 0.2;
  p.pole_friction = 0.01;
  for (bool accel : {false, true}) {
    BulletCartPole direct(p);
    BulletCartPole world(p, world_opt);
    EXPECT_EQ(trajectory_hash(direct, accel), trajectory_hash(world, accel)) << accel;
  }
}

TEST(BulletCartPole, ResetRestoresAnyState) {
  BulletCartPole b{CartPoleParams{}};
  b.step_force(5.0, 0.01);
  const CartPoleState s{1.5, -2.0, -3.0, 4.0};
  b.reset(s);
  const CartPoleState got = b.state();
  EXPECT_EQ(got.x, s.x);
  EXPECT_EQ(got.x_dot, s.x_dot);
  EXPECT_EQ(got.theta, s.theta);
  EXPECT_EQ(got.theta_dot, s.theta_dot);
}

TEST(BulletCartPole, SubstepsEqualSmallerSteps) {
  BulletOptions o;
  o.substeps = 4;
  BulletCartPole sub(CartPoleParams{}, o);
  BulletCartPole fine{CartPoleParams{}};
  const CartPoleState s0{0.0, 0.0, 0.3, 0.0};
  sub.reset(s0);
  fine.reset(s0);
  for (int i = 0; i < 50; ++i) {
    sub.step_force(1.0, 0.02);
    for (int k = 0; k < 4; ++k) fine.step_force(1.0, 0.005);
  }
  EXPECT_NEAR(sub.state().theta, fine.state().theta, 1e-12);
  EXPECT_NEAR(sub.state().x, fine.state().x, 1e-12);
}

TEST(BulletCartPole, FastSpinIsNotClamped) {
  // Bullet's default cap of 100 rad/s on joint velocities would clamp this.
  BulletCartPole b{CartPoleParams{}};
  b.reset({0.0, 0.0, 0.0, 150.0});
  b.step_force(0.0, 0.001);
  EXPECT_GT(b.state().theta_dot, 140.0);
}

// The swing-up turns the pole through full circles: Bullet's revolute joint has no angle limit
// or wrap, and it follows the exact equations over many turns, under force and under
// prescribed acceleration alike.
TEST(BulletCartPole, FullTurnsFollowTheExactEquations) {
  constexpr double kH = 0.01;
  constexpr int kSteps = 400;          // 4 s
  constexpr double kSpin = 12.0;       // [rad/s] above the 7.7 rad/s a swing from the top reaches
  constexpr double kTolerance = 1e-9;  // same map, different arithmetic (as in validation.cpp)
  for (const bool acceleration : {false, true}) {
    BulletCartPole b{CartPoleParams{}};
    AnalyticCartPole a{CartPoleParams{}, Integrator::SemiImplicitEuler};
    const CartPoleState start{0.0, 0.0, std::numbers::pi, kSpin};
    b.reset(start);
    a.reset(start);
    Rng rng(3);
    double max_err = 0.0;
    for (int i = 0; i < kSteps; ++i) {
      const double u = rng.uniform(-2.0, 2.0);
      const Actuation act = acceleration ? Actuation::Acceleration : Actuation::Force;
      b.step(act, u, kH);
      a.step(act, u, kH);
      max_err = std::max(max_err, std::abs(b.state().theta - a.state().theta));
      max_err = std::max(max_err, std::abs(b.state().theta_dot - a.state().theta_dot));
    }
    EXPECT_GT(b.state().theta, std::numbers::pi + 3 * 2 * std::numbers::pi);  // > 3 turns
    EXPECT_LT(max_err, kTolerance) << "acceleration " << acceleration;
  }
}

TEST(BulletCartPole, MoveKeepsTheWorld) {
  BulletCartPole a{CartPoleParams{}};
  a.reset({0.0, 1.0, 0.1, 0.0});
  BulletCartPole b = std::move(a);
  b.step_force(0.0, 0.01);
  EXPECT_GT(b.state().x, 0.0);
}

TEST(BulletCartPole, RejectsBadOptionsAndRk4Acceleration) {
  BulletOptions bad;
  bad.substeps = 0;
  EXPECT_THROW(BulletCartPole(CartPoleParams{}, bad), UsageError);
  CartPoleParams p;
  p.gravity = 0.0;
  EXPECT_THROW(BulletCartPole{p}, UsageError);
  BulletOptions rk4;
  rk4.rk4 = true;
  BulletCartPole b(CartPoleParams{}, rk4);
  EXPECT_THROW(b.step_acceleration(1.0, 0.01), UsageError);
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CAC_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CAC_TEST_ASAN 1
#endif

// The address space this process holds now [bytes] (/proc/self/statm's first field, in pages).
long long address_space_bytes() {
  long long pages = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%lld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return pages * 4096;
}

// Under an address-space limit, building worlds until memory runs out ends in std::bad_alloc
// (Bullet's allocator returns null by default and Bullet then writes through it: SIGSEGV). In a
// forked child, since the limit is the process's; exit 0 = bad_alloc caught.
[[maybe_unused]] void build_until_bad_alloc(const BulletOptions& o) {  // unused under ASan
  constexpr long long kHeadroom = 64LL << 20U;  // [bytes] beyond what the process holds
  const rlimit limit{static_cast<rlim_t>(address_space_bytes() + kHeadroom),
                     static_cast<rlim_t>(address_space_bytes() + kHeadroom)};
  if (setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(2);
  std::vector<std::unique_ptr<BulletCartPole>> held;
  held.reserve(1U << 20U);  // the vector itself does not run out first
  try {
    for (int i = 0; i < (1 << 20); ++i) {
      held.push_back(std::make_unique<BulletCartPole>(CartPoleParams{}, o));
      held.back()->step_force(1.0, 0.01);  // the first step sizes the scratch space
    }
  } catch (const std::bad_alloc&) {
    std::_Exit(0);
  }
  std::_Exit(3);  // 2^20 worlds fit in 64 MB: not a world's size
}

TEST(BulletCartPole, RunningOutOfMemoryThrowsBadAlloc) {
#ifdef CAC_TEST_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no limit applies";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  BulletOptions direct;
  EXPECT_EXIT(build_until_bad_alloc(direct), testing::ExitedWithCode(0), "");
  BulletOptions world;
  world.world_step = true;
  EXPECT_EXIT(build_until_bad_alloc(world), testing::ExitedWithCode(0), "");
  BulletOptions motor;
  motor.acceleration = AccelerationMethod::JointMotor;
  EXPECT_EXIT(build_until_bad_alloc(motor), testing::ExitedWithCode(0), "");
#endif
}

}  // namespace
}  // namespace cac::sim
