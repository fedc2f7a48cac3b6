// Engine-agnostic cart-pole physics: the interface the tasks and apps step, and a factory
// that builds either the Bullet multibody or the analytic model by name. No Bullet types here.
#pragma once

#include <memory>
#include <string_view>

#include "sim/cartpole_types.h"

namespace cac::sim {

// Time integrator. Bullet supports SemiImplicitEuler (its default) and RK4 (its
// useRK4Integration mode, force actuation only); the analytic model supports all three.
enum class Integrator {
  SemiImplicitEuler,  // velocities first, then positions with the new velocities
  ExplicitEuler,      // Gymnasium CartPole's default "euler": positions with the old velocities
  RK4,                // classic 4th-order Runge-Kutta, input held constant over the step
};

// "semi-implicit" | "euler" | "rk4"; throws UsageError naming the text otherwise.
Integrator parse_integrator(std::string_view name);
const char* integrator_name(Integrator integrator);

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
  virtual CartPoleState state() const = 0;
  virtual const CartPoleParams& params() const = 0;

 protected:
  CartPoleEngine() = default;
  CartPoleEngine(const CartPoleEngine&) = default;
  CartPoleEngine& operator=(const CartPoleEngine&) = default;
};

// engine: "bullet" | "analytic". Throws UsageError for an unknown engine name, an integrator
// the engine lacks (bullet + euler), or invalid params. The engine starts at the zero state.
std::unique_ptr<CartPoleEngine> make_engine(std::string_view engine, Integrator integrator,
                                            const CartPoleParams& params);

}  // namespace cac::sim
