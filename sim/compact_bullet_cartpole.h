// A Bullet cart-pole that keeps only its BulletCarry (112 bytes) and steps on the calling
// thread's BulletCartPole: thousands of them (the vector env's) share a few multibodies that
// stay in the cache, instead of each holding its own 5 KB. The same results as a
// BulletCartPole of the same params and options, bit for bit (tests/sim).
#pragma once

#include "cac/sim/bullet_cartpole.h"
#include "cac/sim/cartpole_engine.h"
#include "cac/sim/cartpole_types.h"

namespace cac::sim {

class CompactBulletCartPole final : public CartPoleEngine {
 public:
  // The options must take the direct path (BulletOptions::direct; std::logic_error otherwise);
  // throws UsageError as BulletCartPole does, std::bad_alloc if this thread's multibody does
  // not fit. Starts at the zero state.
  explicit CompactBulletCartPole(const CartPoleParams& params, const BulletOptions& options = {});

  void reset(const CartPoleState& state) override;
  void step_force(double force_N, double h_s) override;
  void step_acceleration(double accel_mps2, double h_s) override;
  CartPoleState state() const override { return carry_.state; }
  const CartPoleParams& params() const override { return params_; }
  const BulletOptions& options() const { return options_; }

 private:
  // This thread's multibody, resumed at carry_ (built on the thread's first step, and again
  // when the previous step on this thread was another task's: other params or options).
  BulletCartPole& resumed() const;

  CartPoleParams params_;
  BulletOptions options_;
  BulletCarry carry_;
};

}  // namespace cac::sim
