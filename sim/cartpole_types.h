// Plain data of the cart-pole: its state and its physical parameters (SI units).
// Shared by the physics (sim), the tasks and the renderer; no Bullet types here.
#pragma once

namespace cac::sim {

// Gymnasium's convention: theta = 0 upright, theta > 0 leans the pole tip toward +x;
// positive force or acceleration pushes the cart toward +x.
struct CartPoleState {
  double x = 0.0;          // cart position [m]
  double x_dot = 0.0;      // cart velocity [m/s]
  double theta = 0.0;      // pole angle from upright [rad]
  double theta_dot = 0.0;  // pole angular velocity [rad/s]
};

// Physical parameters. Defaults are the classic Barto-Sutton-Anderson / Gymnasium values.
struct CartPoleParams {
  double cart_mass = 1.0;         // [kg]
  double pole_mass = 0.1;         // [kg], uniform rod
  double pole_half_length = 0.5;  // [m], pivot to centre of mass
  double gravity = 9.8;           // [m/s^2]
  double cart_friction = 0.0;     // viscous joint friction of the cart [N s/m]
  double pole_friction = 0.0;     // viscous joint friction of the pole [N m s/rad]

  // Throws cac::UsageError naming the first invalid field.
  void validate() const;
};

}  // namespace cac::sim
