// A camera that follows the cart smoothly along the track: it eases towards the cart with a
// time constant, but never lets the cart leave a central band of the image.
#pragma once

namespace cac::render {

struct CameraFollowParams {
  // [s] time constant of the easing: long enough that the wobble of a balancing cart does
  // not shake the picture, short enough that a drifting cart stays near the centre.
  double time_constant_s = 0.6;
  // [m] the cart is kept at most this far from the camera centre (hard clamp). With the
  // default 6.4 m view, 2.0 m keeps the whole cart and a leaning pole inside the frame.
  double max_offset_m = 2.0;
};

class CameraFollow {
 public:
  CameraFollow(double start_x, const CameraFollowParams& params = {});

  // Advances by dt seconds towards cart_x and returns the new camera x [m]. Deterministic:
  // the same sequence of calls gives the same camera path.
  double update(double cart_x, double dt);
  double x() const { return x_; }

 private:
  CameraFollowParams params_;
  double x_;
};

}  // namespace cac::render
