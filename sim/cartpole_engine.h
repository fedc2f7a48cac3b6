// Engine-agnostic cart-pole physics: the interface the tasks and apps step, and a factory
// that builds either the Bullet multibody or the analytic model. The engine, integrator and
// actuation are named enums (base/enum_names.h). No Bullet types here.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>

#include "cac/base/enum_names.h"
#include "cac/sim/cartpole_types.h"

namespace cac::sim {

// Time integrator. Bullet supports SemiImplicitEuler (its default) and RK4 (its
// useRK4Integration mode, force actuation only); the analytic model supports all three.
enum class Integrator {
  SemiImplicitEuler,  // velocities first, then positions with the new velocities
  ExplicitEuler,      // Gymnasium CartPole's default "euler": positions with the old velocities
  RK4,                // classic 4th-order Runge-Kutta, input held constant over the step
};

constexpr auto enum_names(Integrator) {
  return std::array{EnumName{Integrator::SemiImplicitEuler, "semi-implicit"},
                    EnumName{Integrator::ExplicitEuler, "euler"}, EnumName{Integrator::RK4, "rk4"}};
}
constexpr std::string_view enum_noun(Integrator) { return "integrator"; }
// "unknown integrator 'TEXT' (expected semi-implicit, euler or rk4)"; `what` is not part of it
// (the message predates the enum and is kept word for word).
std::string enum_unknown_message(Integrator, std::string_view what, std::string_view text);

// The physics engine: Bullet's Featherstone multibody, or the exact equations integrated here.
enum class Engine { Bullet, Analytic };
constexpr auto enum_names(Engine) {
  return std::array{EnumName{Engine::Bullet, "bullet"}, EnumName{Engine::Analytic, "analytic"}};
}
constexpr std::string_view enum_noun(Engine) { return "engine"; }
// "WHAT: unknown engine 'TEXT' (bullet | analytic)".
std::string enum_unknown_message(Engine, std::string_view what, std::string_view text);

// What a step's input is: a horizontal force on the cart [N], or the cart's prescribed
// acceleration [m/s^2].
enum class Actuation { Force, Acceleration };
constexpr auto enum_names(Actuation) {
  return std::array{EnumName{Actuation::Force, "force"},
                    EnumName{Actuation::Acceleration, "acceleration"}};
}
constexpr std::string_view enum_noun(Actuation) { return "actuation"; }
// "WHAT: unknown actuation 'TEXT' (expected force or acceleration)".
std::string enum_unknown_message(Actuation, std::string_view what, std::string_view text);

// One cart-pole world. Inputs are held constant over a step of h seconds.
class CartPoleEngine {
 public:
  virtual ~CartPoleEngine() = default;

  // Puts the cart-pole in `state` with no history: the following steps depend only on it and
  // on the inputs (bit-identical trajectories for identical inputs).
  virtual void reset(const CartPoleState& state) = 0;
  // Advances h_s seconds with a horizontal force force_N [N] on the cart (+ pushes toward +x).
  virtual void step_force(double force_N, double h_s) = 0;
  // Advances h_s seconds with the cart's acceleration prescribed to accel_mps2 [m/s^2]; the
  // pole then follows theta'' = 3/(4l) (g sin(theta) - a cos(theta)) (minus pole friction).
  virtual void step_acceleration(double accel_mps2, double h_s) = 0;
  // step_force or step_acceleration, as `actuation` says.
  void step(Actuation actuation, double input, double h_s) {
    if (actuation == Actuation::Acceleration) {
      step_acceleration(input, h_s);
    } else {
      step_force(input, h_s);
    }
  }
  virtual CartPoleState state() const = 0;
  virtual const CartPoleParams& params() const = 0;

 protected:
  CartPoleEngine() = default;
  CartPoleEngine(const CartPoleEngine&) = default;
  CartPoleEngine& operator=(const CartPoleEngine&) = default;
};

// Where a Bullet engine keeps its multibody: its own (5 KB each), or the calling thread's,
// shared by every engine of the same task, each engine keeping only its compact state
// (CompactBulletCartPole: for thousands of them, as the vector env holds). The same results
// bit for bit. RK4 always has its own (it steps through a world).
enum class BulletBody { Own, PerThread };

// Throws UsageError for an integrator the engine lacks (bullet + euler) or invalid params.
// The engine starts at the zero state.
std::unique_ptr<CartPoleEngine> make_engine(Engine engine, Integrator integrator,
                                            const CartPoleParams& params,
                                            BulletBody body = BulletBody::Own);

// True if all four components of `s` are finite.
bool finite(const CartPoleState& s);

}  // namespace cac::sim
