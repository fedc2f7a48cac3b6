// What one rendered frame shows: the time, the cart-pole state, and the learner's signals.
// Plain data shared by the renderer, the frame sampler and the episode writer.
#pragma once

#include <cmath>
#include <limits>

#include "cac/sim/cartpole_types.h"

namespace cac::render {

struct FrameInfo {
  double t = 0.0;              // time since the episode start [s]
  sim::CartPoleState state{};  // cart-pole state at t
  // The critic's value V (or the TD signal) at t; NaN when unknown (drawn as "--").
  double value = std::numeric_limits<double>::quiet_NaN();
  double action = 0.0;  // force [N] (or acceleration [m/s^2]) applied from t on

  bool has_value() const { return std::isfinite(value); }
};

}  // namespace cac::render
