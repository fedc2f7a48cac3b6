// Resampling of a trajectory onto the video's frame clock.
#include "cac/render/frame_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"

namespace cac::render {

namespace {

// Frame times within this fraction of a frame past the end still count, so a 10 s trajectory
// at dt = 0.02 (whose last t is 9.999999... in floating point) gives its 501st frame.
constexpr double kEndToleranceFrames = 1e-6;
// [s] a frame time this close to a sample's time is that sample's time (70 * 0.01 exceeds
// 35 / 50.0 by one ulp): the frame then shows that sample's action, not the previous one's.
constexpr double kSameTimeTolerance = 1e-9;

double lerp(double a, double b, double u) { return a + (b - a) * u; }

}  // namespace

std::vector<FrameInfo> resample_to_fps(const std::vector<FrameInfo>& samples, double fps,
                                       double seconds) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw UsageError("fps " + format_double(fps) + " must be positive");
  }
  if (samples.empty()) throw UsageError("trajectory has no samples");
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (!(samples[i].t > samples[i - 1].t)) {
      throw UsageError("trajectory time is not strictly increasing at sample " + std::to_string(i) +
                       " (t = " + format_double(samples[i].t) + ")");
    }
  }
  const double t0 = samples.front().t;
  double t_end = samples.back().t;
  if (seconds > 0.0) t_end = std::min(t_end, t0 + seconds);
  const double tolerance = kEndToleranceFrames / fps;

  std::vector<FrameInfo> frames;
  std::size_t i = 0;  // samples[i].t <= t < samples[i + 1].t
  for (long long k = 0;; ++k) {
    // From k rather than by accumulation, so frame times do not drift.
    const double t = t0 + static_cast<double>(k) / fps;
    if (t > t_end + tolerance) break;
    while (i + 1 < samples.size() && samples[i + 1].t <= t + kSameTimeTolerance) ++i;
    FrameInfo f;
    if (i + 1 >= samples.size()) {
      f = samples.back();
    } else {
      const FrameInfo& a = samples[i];
      const FrameInfo& b = samples[i + 1];
      const double u = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
      f.state.x = lerp(a.state.x, b.state.x, u);
      f.state.x_dot = lerp(a.state.x_dot, b.state.x_dot, u);
      f.state.theta = lerp(a.state.theta, b.state.theta, u);
      f.state.theta_dot = lerp(a.state.theta_dot, b.state.theta_dot, u);
      f.value = (a.has_value() && b.has_value()) ? lerp(a.value, b.value, u) : a.value;
      f.action = a.action;
    }
    f.t = t;
    frames.push_back(f);
  }
  return frames;
}

}  // namespace cac::render
