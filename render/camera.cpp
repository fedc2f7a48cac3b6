// Exponential easing of the camera towards the cart, with a clamp that keeps the cart in view.
#include "cac/render/camera.h"

#include <algorithm>
#include <cmath>

namespace cac::render {

CameraFollow::CameraFollow(double start_x, const CameraFollowParams& params)
    : params_(params), x_(start_x) {}

double CameraFollow::update(double cart_x, double dt) {
  if (dt > 0.0 && params_.time_constant_s > 0.0) {
    // Exact discretisation of dx/dt = (cart - x) / tau, so the easing is frame-rate independent.
    const double alpha = 1.0 - std::exp(-dt / params_.time_constant_s);
    x_ += alpha * (cart_x - x_);
  } else if (params_.time_constant_s <= 0.0) {
    x_ = cart_x;
  }
  x_ = std::clamp(x_, cart_x - params_.max_offset_m, cart_x + params_.max_offset_m);
  return x_;
}

}  // namespace cac::render
