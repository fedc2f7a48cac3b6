// The 1983 box edges in SI units.
#include "cac/tasks/cartpole/cartpole_boxes.h"

#include <limits>
#include <numbers>

namespace cac::tasks {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kXEdge = 0.8;             // [m]
constexpr double kXDotEdge = 0.5;          // [m/s]
constexpr double kThetaSmallDeg = 1.0;     // [deg]
constexpr double kThetaLargeDeg = 6.0;     // [deg]
constexpr double kThetaDotEdgeDeg = 50.0;  // [deg/s]

}  // namespace

core::BoxCode cartpole_box_code(double fail_x, double fail_theta_deg) {
  const double th1 = kThetaSmallDeg * kDegToRad;
  const double th6 = kThetaLargeDeg * kDegToRad;
  const double thf = fail_theta_deg * kDegToRad;
  const double thd = kThetaDotEdgeDeg * kDegToRad;
  return core::BoxCode({{"x", {-fail_x, -kXEdge, kXEdge, fail_x}},
                        {"x_dot", {-kInf, -kXDotEdge, kXDotEdge, kInf}},
                        {"theta", {-thf, -th6, -th1, 0.0, th1, th6, thf}},
                        {"theta_dot", {-kInf, -thd, thd, kInf}}});
}

}  // namespace cac::tasks
