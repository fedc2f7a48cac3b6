// CompactBulletCartPole: a BulletCarry stepped on the calling thread's BulletCartPole.
#include "cac/sim/compact_bullet_cartpole.h"

#include <bit>
#include <cstdint>
#include <memory>
#include <stdexcept>

namespace cac::sim {

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Bit for bit, not ==: a multibody of -0.0 friction is not one of +0.0. A field added to
// either struct must be compared here too: the size checks stop the build until it is.
static_assert(sizeof(CartPoleParams) == 6 * sizeof(double), "compare the new field in same()");
static_assert(sizeof(BulletOptions) <= 4 * sizeof(int), "compare the new field in same()");
bool same(const CartPoleParams& a, const CartPoleParams& b) {
  return same_bits(a.cart_mass, b.cart_mass) && same_bits(a.pole_mass, b.pole_mass) &&
         same_bits(a.pole_half_length, b.pole_half_length) && same_bits(a.gravity, b.gravity) &&
         same_bits(a.cart_friction, b.cart_friction) && same_bits(a.pole_friction, b.pole_friction);
}

bool same(const BulletOptions& a, const BulletOptions& b) {
  return a.rk4 == b.rk4 && a.substeps == b.substeps && a.acceleration == b.acceleration &&
         a.world_step == b.world_step;
}

// One multibody per thread, for the params and options it last stepped. A thread that
// alternates between tasks rebuilds it at each switch (0.3 us of CPU): correct, only slower;
// the vector env's threads each step one task.
BulletCartPole& thread_body(const CartPoleParams& p, const BulletOptions& o) {
  thread_local std::unique_ptr<BulletCartPole> body;
  if (!body || !same(body->params(), p) || !same(body->options(), o)) {
    body.reset();  // the old one's memory first, for a thread short of it
    body = std::make_unique<BulletCartPole>(p, o);
  }
  return *body;
}

}  // namespace

CompactBulletCartPole::CompactBulletCartPole(const CartPoleParams& params,
                                             const BulletOptions& options)
    : params_(params), options_(options) {
  params_.validate();
  options_.validate();
  if (!options_.direct()) {
    throw std::logic_error("CompactBulletCartPole: the options take the world path");
  }
  reset(CartPoleState{});
}

BulletCartPole& CompactBulletCartPole::resumed() const {
  BulletCartPole& body = thread_body(params_, options_);
  body.resume(carry_);
  return body;
}

// Through the multibody, so that the link caches are setJointPos's, as BulletCartPole::reset
// leaves them.
void CompactBulletCartPole::reset(const CartPoleState& state) {
  BulletCartPole& body = thread_body(params_, options_);
  body.reset(state);
  carry_ = body.carry();
}

void CompactBulletCartPole::step_force(double force_N, double h_s) {
  BulletCartPole& body = resumed();
  body.step_force(force_N, h_s);
  carry_ = body.carry();
}

void CompactBulletCartPole::step_acceleration(double accel_mps2, double h_s) {
  BulletCartPole& body = resumed();
  body.step_acceleration(accel_mps2, h_s);
  carry_ = body.carry();
}

}  // namespace cac::sim
