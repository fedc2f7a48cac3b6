// What the agent observes of the cart-pole: the interface of the registered observation codes
// (tasks/cartpole/observations/registry.h: scaled, boxes, trig, rbf) and what a code reads of
// a step. Knows no part: a code's parameters are its own (task.observation selects it).
#pragma once

#include <array>
#include <span>

#include "cac/base/rng.h"
#include "cac/sim/cartpole_types.h"

namespace cac::tasks {

struct CartPoleTaskParams;

// One step as an observation code sees it.
struct ObservationInput {
  const sim::CartPoleState& state;
  double track_origin;  // [m] x from which the track is measured
  double pole_angle;    // [rad] theta, wrapped into [-pi, pi] on a free joint
  Rng& noise;           // the task's observation-noise stream (draws are part of the results)
};

// (x - origin, x_dot, pole angle, theta_dot) in SI units, each plus Gaussian noise of std
// obs_noise_std in scaled units (4 draws in that order; none when obs_noise_std is 0).
std::array<double, 4> noisy_state(const ObservationInput& in, const CartPoleTaskParams& p);

class ObservationCode {
 public:
  virtual ~ObservationCode() = default;
  virtual int dim() const = 0;  // values of an observation
  // The observation of in.state into out (size dim()), drawing its noise from in.noise.
  virtual void observe(const ObservationInput& in, std::span<double> out) = 0;
};

}  // namespace cac::tasks
