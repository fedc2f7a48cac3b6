// The cart-pole as a Bullet Featherstone multibody (double precision). Bullet stays behind a
// pimpl: this header includes no Bullet header, so any module may include it.
#pragma once

#include <memory>

#include "cac/sim/cartpole_engine.h"
#include "cac/sim/cartpole_types.h"

namespace cac::sim {

// How step_acceleration makes the cart follow a commanded acceleration.
enum class AccelerationMethod {
  // Applies the inverse-dynamics force of the exact equations: exact and the fastest (no
  // constraint solver in the loop). The default.
  InverseDynamics,
  // A btMultiBodyJointMotor on the prismatic joint with velocity target v + a h: Bullet's own
  // mechanism, kept to cross-check the first; slower (a constraint solve per step).
  JointMotor,
};

struct BulletOptions {
  // Bullet's useRK4Integration. Exact to ~1e-11 at 1 ms under force actuation, but Bullet's RK4
  // is wrong with motors, and the joint friction torque is held over the step (first order);
  // step_acceleration throws UsageError in this mode.
  bool rk4 = false;
  // Physics steps per step_force/step_acceleration call, each of h / substeps seconds.
  int substeps = 1;
  AccelerationMethod acceleration = AccelerationMethod::InverseDynamics;
  // Step through btMultiBodyDynamicsWorld::stepSimulation rather than calling the multibody's
  // articulated-body algorithm and position update directly. Bit-identical results (tested);
  // the direct path skips the world's collision, island and solver bookkeeping and is ~2x
  // faster, and builds no world at all (the multibody alone, a few KB; BENCHMARKS.md). RK4 and
  // the joint motor always use the world (they need its integrator / solver).
  bool world_step = false;

  // Throws UsageError naming the invalid field.
  void validate() const;
  // True for the direct path: no world, every step the multibody's own (see world_step).
  bool direct() const;
};

// Everything a BulletCartPole on the direct path carries from one step to the next
// (bullet_cartpole.cpp says why nothing else does): the joint coordinates, and the link
// transforms Bullet caches from them. 112 bytes, against the multibody's 5 KB.
struct BulletCarry {
  CartPoleState state;
  double pole_rotation[4] = {0.0, 0.0, 0.0, 1.0};  // the pole's parent-to-link quaternion
  double cart_offset[3] = {};  // [m], each link's parent-to-link centre-of-mass vector
  double pole_offset[3] = {};  // [m], in the link's frame
};

// Fixed base; link 0 prismatic along +x (the cart), link 1 revolute about +y (the pole), Z up,
// gravity -z, so +theta leans the tip toward +x. Damping 0 and Bullet's velocity and impulse
// caps lifted, so the multibody integrates the exact equations (semi-implicit Euler).
class BulletCartPole final : public CartPoleEngine {
 public:
  explicit BulletCartPole(const CartPoleParams& params, const BulletOptions& options = {});
  ~BulletCartPole() override;
  BulletCartPole(BulletCartPole&&) noexcept;
  BulletCartPole& operator=(BulletCartPole&&) noexcept;
  BulletCartPole(const BulletCartPole&) = delete;
  BulletCartPole& operator=(const BulletCartPole&) = delete;

  void reset(const CartPoleState& state) override;
  void step_force(double force_N, double h_s) override;
  void step_acceleration(double accel_mps2, double h_s) override;
  CartPoleState state() const override;
  const CartPoleParams& params() const override { return params_; }
  const BulletOptions& options() const { return options_; }

  // The direct path's whole state. resume() puts a cart-pole of the same params and options
  // where carry() of another one was taken: its next steps are that one's, bit for bit, so
  // one multibody can step any number of cart-poles in turn (CompactBulletCartPole). Both
  // throw std::logic_error on the world path (its world carries more).
  BulletCarry carry() const;
  void resume(const BulletCarry& c);

 private:
  struct Dynamics;  // the dynamics world, only for steps through it (bullet_cartpole.cpp)
  struct World;     // the Bullet objects, defined in bullet_cartpole.cpp
  CartPoleParams params_;
  BulletOptions options_;
  std::unique_ptr<World> world_;
};

}  // namespace cac::sim
