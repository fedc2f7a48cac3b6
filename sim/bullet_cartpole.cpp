// Bullet Featherstone cart-pole: builds the multibody world and steps it under force or
// prescribed-acceleration actuation. The only translation unit of the project with Bullet.
#include "cac/sim/bullet_cartpole.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btAlignedAllocator.h>

#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

#include "cac/base/error.h"
#include "cac/sim/analytic_cartpole.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "sim must be built against Bullet's float64 build (pkg-config bullet-float64)"
#endif

namespace cac::sim {

namespace {

constexpr int kCartLink = 0;
constexpr int kPoleLink = 1;
constexpr int kLinks = 2;
constexpr int kBaseDofs = 6;  // btMultiBody's velocity vector: the base's 6, then the joints'
// Bullet clamps joint velocities to 100 (m/s, rad/s) and impulses to 1000 N s by default;
// a fast-spinning pole would be silently clamped. These values are never reached.
constexpr double kUncappedVelocity = 1e12;
constexpr double kUncappedImpulse = 1e12;
// The cart's rotational inertia never enters (prismatic joint on a fixed base), but Bullet
// wants a positive one: that of a 1 m box of the cart's mass is as good as any.
constexpr double kCartInertiaPerKg = 1.0 / 6.0;  // [m^2], (1/12)(1^2 + 1^2)
// The pole's inertia about its own axis never enters (it only rotates about y); a 1 cm rod
// radius gives Bullet a positive value.
constexpr double kPoleRadius = 0.01;  // [m]
// Collider half-extents: only there because Bullet never solves a joint motor on links
// without colliders. Collision group and mask 0, so they collide with nothing.
constexpr double kColliderHalfExtent = 0.05;  // [m]
// Motor gain on the velocity error: 1 makes the solver hit the velocity target exactly.
constexpr double kMotorVelocityGain = 1.0;

// Bullet allocates through btAlignedAlloc, whose default returns null when memory runs out and
// then writes through it (SIGSEGV). This allocator throws std::bad_alloc instead, so a world
// that does not fit fails like any C++ allocation (MemoryError in Python). Installed once,
// before the first world; it frees with free(), as the default does, so blocks from before
// the switch are freed alike.
void* throwing_alloc(std::size_t size) {
  void* p = std::malloc(size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void install_throwing_allocator() {
  [[maybe_unused]] static const bool kInstalled = [] {
    btAlignedAllocSetCustom(throwing_alloc, std::free);
    return true;
  }();
}

// The collision pools a world needs when nothing collides (every collider has group and mask
// 0): one manifold and one algorithm. Bullet's defaults (4,096 of each) take 7 MB per world and
// 0.1 ms to clear; a pool that runs dry falls back to the heap, so no result depends on this.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 1;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 1;
  return info;
}

}  // namespace

void BulletOptions::validate() const {
  if (substeps < 1) {
    throw UsageError("bullet option substeps must be >= 1, got " + std::to_string(substeps));
  }
}

bool BulletOptions::direct() const {
  return !world_step && !rk4 && acceleration != AccelerationMethod::JointMotor;
}

// The dynamics world and its collision machinery: built only for the steps that go through it
// (world_step, RK4, the joint motor). The direct step needs none of it: the multibody alone.
struct BulletCartPole::Dynamics {
  btDefaultCollisionConfiguration collision_config{small_pools()};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
};

// Member order matters: destruction runs in reverse, so the body and its colliders leave the
// world (in ~World) before the world dies, and the colliders die before the shape.
struct BulletCartPole::World {
  std::unique_ptr<Dynamics> dynamics;  // null on the direct path
  btBoxShape collider_shape{
      btVector3(kColliderHalfExtent, kColliderHalfExtent, kColliderHalfExtent)};
  std::unique_ptr<btMultiBody> body;
  std::unique_ptr<btMultiBodyLinkCollider> colliders[kLinks];
  std::unique_ptr<btMultiBodyJointMotor> motor;
  bool direct = false;  // step the multibody directly, bypassing the world (see BulletOptions)
  btVector3 link_gravity_force[kLinks];  // [N], what btMultiBodyDynamicsWorld::applyGravity adds
  // Scratch space of the articulated-body algorithm, sized on the first step and reused: no
  // allocation per step.
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;

  World(const CartPoleParams& p, const BulletOptions& o) {
    direct = o.direct();
    const btVector3 gravity(0.0, 0.0, -p.gravity);
    if (!direct) {
      dynamics = std::make_unique<Dynamics>();
      dynamics->world.setGravity(gravity);
    }
    body = std::make_unique<btMultiBody>(kLinks, /*mass=*/0.0, btVector3(0.0, 0.0, 0.0),
                                         /*fixedBase=*/true, /*canSleep=*/false);
    const btQuaternion identity(0.0, 0.0, 0.0, 1.0);
    const btVector3 zero(0.0, 0.0, 0.0);
    const double cart_i = kCartInertiaPerKg * p.cart_mass;
    body->setupPrismatic(kCartLink, p.cart_mass, btVector3(cart_i, cart_i, cart_i),
                         /*parent=*/-1, identity, /*jointAxis=*/btVector3(1.0, 0.0, 0.0),
                         /*parentComToThisPivotOffset=*/zero, /*thisPivotToThisComOffset=*/zero,
                         /*disableParentCollision=*/true);
    // Uniform rod of length 2l about its centre: (1/12) m (2l)^2 = m l^2 / 3 across the rod.
    const double l = p.pole_half_length;
    const double i_across = p.pole_mass * l * l / 3.0;
    const double i_along = 0.5 * p.pole_mass * kPoleRadius * kPoleRadius;
    body->setupRevolute(kPoleLink, p.pole_mass, btVector3(i_across, i_across, i_along),
                        /*parent=*/kCartLink, identity, /*jointAxis=*/btVector3(0.0, 1.0, 0.0),
                        /*parentComToThisPivotOffset=*/zero,
                        /*thisPivotToThisComOffset=*/btVector3(0.0, 0.0, l),
                        /*disableParentCollision=*/true);
    body->finalizeMultiDof();
    // Bullet's defaults add drag (damping 0.04) and clamp velocities and impulses.
    body->setLinearDamping(0.0);
    body->setAngularDamping(0.0);
    body->setMaxCoordinateVelocity(kUncappedVelocity);
    body->setMaxAppliedImpulse(kUncappedImpulse);
    body->setCanSleep(false);
    body->useRK4Integration(o.rk4);
    for (int link = 0; link < kLinks; ++link) {
      link_gravity_force[link] = gravity * body->getLinkMass(link);
    }
    if (direct) return;

    // A failed allocation past this point must not leave the world pointing at freed objects.
    try {
      join_world(o);
    } catch (...) {
      leave_world();
      throw;
    }
  }

  ~World() { leave_world(); }
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) = delete;
  World& operator=(World&&) = delete;

  void join_world(const BulletOptions& o) {
    btMultiBodyDynamicsWorld& world = dynamics->world;
    world.addMultiBody(body.get(), /*group=*/0, /*mask=*/0);
    if (o.acceleration != AccelerationMethod::JointMotor) return;
    for (int link = 0; link < kLinks; ++link) {
      auto& c = colliders[link];
      c = std::make_unique<btMultiBodyLinkCollider>(body.get(), link);
      c->setCollisionShape(&collider_shape);
      world.addCollisionObject(c.get(), /*group=*/0, /*mask=*/0);
      body->getLink(link).m_collider = c.get();
    }
    motor = std::make_unique<btMultiBodyJointMotor>(body.get(), kCartLink, 0.0, 0.0);
    world.addMultiBodyConstraint(motor.get());
  }

  // Removes from the world whatever join_world added (removing what was not added is a no-op).
  void leave_world() {
    if (!dynamics) return;
    btMultiBodyDynamicsWorld& world = dynamics->world;
    if (motor) world.removeMultiBodyConstraint(motor.get());
    for (auto& c : colliders) {
      if (c) world.removeCollisionObject(c.get());
    }
    world.removeMultiBody(body.get());
  }

  // One physics step of h seconds with the joint torques applied; Bullet clears them after
  // every step, so they are applied every time. stepSimulation(h, 0) takes one step of exactly
  // h (the default arguments would take 1/60 s steps and interpolate).
  void step(double cart_force_N, double pole_torque_Nm, double h) {
    body->addJointTorque(kCartLink, cart_force_N);
    body->addJointTorque(kPoleLink, pole_torque_Nm);
    if (!direct) {
      dynamics->world.stepSimulation(h, 0, h);
      return;
    }
    // What the world's step does for a lone multibody without contacts or constraints: add
    // gravity, run the articulated-body algorithm (which also updates the joint velocities,
    // v += a h), advance positions with the new velocities, clear the applied forces.
    body->addLinkForce(kCartLink, link_gravity_force[kCartLink]);
    body->addLinkForce(kPoleLink, link_gravity_force[kPoleLink]);
    body->computeAccelerationsArticulatedBodyAlgorithmMultiDof(
        h, scratch_r, scratch_v, scratch_m, /*isConstraintPass=*/false,
        /*jointFeedbackInWorldSpace=*/false, /*jointFeedbackInJointFrame=*/false);
    body->stepPositionsMultiDof(h);
    body->clearForcesAndTorques();
  }
};

BulletCartPole::BulletCartPole(const CartPoleParams& params, const BulletOptions& options)
    : params_(params), options_(options) {
  params_.validate();
  options_.validate();
  install_throwing_allocator();
  world_ = std::make_unique<World>(params_, options_);
  reset(CartPoleState{});
}

BulletCartPole::~BulletCartPole() = default;
BulletCartPole::BulletCartPole(BulletCartPole&&) noexcept = default;
BulletCartPole& BulletCartPole::operator=(BulletCartPole&&) noexcept = default;

void BulletCartPole::reset(const CartPoleState& s) {
  btMultiBody& b = *world_->body;
  b.setJointPos(kCartLink, s.x);
  b.setJointVel(kCartLink, s.x_dot);
  b.setJointPos(kPoleLink, s.theta);
  b.setJointVel(kPoleLink, s.theta_dot);
  b.clearForcesAndTorques();
  // The sequential-impulse solver draws from an internal random seed: restart it so a run
  // depends only on its inputs (the direct path has no solver).
  if (world_->dynamics) world_->dynamics->solver.reset();
}

void BulletCartPole::step_force(double force_N, double h_s) {
  btMultiBody& b = *world_->body;
  if (world_->motor) world_->motor->setMaxAppliedImpulse(0.0);  // motor off under force control
  const double h = h_s / options_.substeps;
  for (int i = 0; i < options_.substeps; ++i) {
    // Viscous joint friction, from the velocity at the start of the step: the same
    // discretisation as the analytic semi-implicit Euler.
    world_->step(force_N - params_.cart_friction * b.getJointVel(kCartLink),
                 -params_.pole_friction * b.getJointVel(kPoleLink), h);
  }
}

void BulletCartPole::step_acceleration(double accel_mps2, double h_s) {
  if (options_.rk4) {
    throw UsageError(
        "bullet engine: integrator rk4 supports force actuation only (Bullet's RK4 mode is "
        "wrong with motors); use semi-implicit for acceleration actuation");
  }
  btMultiBody& b = *world_->body;
  const double h = h_s / options_.substeps;
  for (int i = 0; i < options_.substeps; ++i) {
    const double pole_torque = -params_.pole_friction * b.getJointVel(kPoleLink);
    if (world_->motor) {
      const double x_dot = b.getJointVel(kCartLink);
      world_->motor->setVelocityTarget(x_dot + accel_mps2 * h, kMotorVelocityGain);
      world_->motor->setMaxAppliedImpulse(kUncappedImpulse);
      world_->step(0.0, pole_torque, h);
    } else {
      // The force whose exact response is the commanded acceleration (friction included).
      world_->step(force_for_acceleration(state(), params_, accel_mps2), pole_torque, h);
    }
  }
}

// What the direct step reads of the multibody (Bullet 3.24's btMultiBody.cpp:
// computeAccelerationsArticulatedBodyAlgorithmMultiDof, applyDeltaVeeMultiDof,
// stepPositionsMultiDof), by where it comes from:
// - set up once from the params and never written by a step: masses, inertias, joint axes and
//   offsets, the cart's parent-to-link rotation (a prismatic joint never updates it), damping,
//   the velocity cap, the gyroscopic-term flag;
// - the fixed base's position, orientation and velocity: the step maps them to themselves
//   exactly (zero velocity: zero acceleration, position += 0, orientation times the identity);
// - written before it is read within each step: the scratch arrays, m_matrixBuf (rotations),
//   m_vectorBuf (h), m_realBuf past the velocities (D^-1), m_internalNeedsJointFeedback;
// - applied forces and joint torques: added by the step and cleared at its end (and by
//   resume(), in case a step was cut short);
// - what carries: the joint positions (m_jointPos[0]) and velocities (m_realBuf), and the link
//   caches stepPositionsMultiDof derives from the positions (updateCacheMultiDof): the pole's
//   m_cachedRotParentToThis and both m_cachedRVector. setJointPos would derive them again
//   (the same function of the same positions: the same bits) at the price of a second sine and
//   cosine per step; carry() copies them instead.
// The world path carries more (the solver's seed, the motor, the collision objects).
BulletCarry BulletCartPole::carry() const {
  if (!world_->direct) throw std::logic_error("BulletCartPole::carry: none on the world path");
  const btMultiBody& b = *world_->body;
  const btMultibodyLink& cart = b.getLink(kCartLink);
  const btMultibodyLink& pole = b.getLink(kPoleLink);
  const btScalar* v = b.getVelocityVector();  // the base's 6 velocities, then the joints'
  BulletCarry c;
  c.state = {cart.m_jointPos[0], v[kBaseDofs + cart.m_dofOffset], pole.m_jointPos[0],
             v[kBaseDofs + pole.m_dofOffset]};
  const btQuaternion& q = pole.m_cachedRotParentToThis;
  for (int k = 0; k < 4; ++k) c.pole_rotation[k] = q[k];
  for (int k = 0; k < 3; ++k) {
    c.cart_offset[k] = cart.m_cachedRVector[k];
    c.pole_offset[k] = pole.m_cachedRVector[k];
  }
  return c;
}

void BulletCartPole::resume(const BulletCarry& c) {
  if (!world_->direct) throw std::logic_error("BulletCartPole::resume: none on the world path");
  btMultiBody& b = *world_->body;
  btMultibodyLink& cart = b.getLink(kCartLink);
  btMultibodyLink& pole = b.getLink(kPoleLink);
  cart.m_jointPos[0] = c.state.x;
  pole.m_jointPos[0] = c.state.theta;
  b.setJointVel(kCartLink, c.state.x_dot);
  b.setJointVel(kPoleLink, c.state.theta_dot);
  const double* q = c.pole_rotation;
  pole.m_cachedRotParentToThis.setValue(q[0], q[1], q[2], q[3]);
  cart.m_cachedRVector.setValue(c.cart_offset[0], c.cart_offset[1], c.cart_offset[2]);
  pole.m_cachedRVector.setValue(c.pole_offset[0], c.pole_offset[1], c.pole_offset[2]);
  b.clearForcesAndTorques();
}

CartPoleState BulletCartPole::state() const {
  const btMultiBody& b = *world_->body;
  return {b.getJointPos(kCartLink), b.getJointVel(kCartLink), b.getJointPos(kPoleLink),
          b.getJointVel(kPoleLink)};
}

}  // namespace cac::sim
