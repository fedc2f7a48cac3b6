// The episode: validate, resample to the frame clock, follow with the camera, keep the V
// history for the trace, render each frame into the FramePipeline, then the CSV.
#include "cac/render/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <utility>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/render/camera.h"
#include "cac/render/frame_sampling.h"
#include "cac/render/trajectory_csv.h"

namespace cac::render {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Plot range covering every finite V of the episode plus a margin, so the trace's scale is
// fixed for the whole video (a range that changed per frame would make the trace jump).
void value_range(const std::vector<FrameInfo>& frames, double& lo, double& hi) {
  lo = 0.0;
  hi = 0.0;
  bool any = false;
  for (const auto& f : frames) {
    if (!f.has_value()) continue;
    lo = any ? std::min(lo, f.value) : f.value;
    hi = any ? std::max(hi, f.value) : f.value;
    any = true;
  }
  constexpr double kMinSpan = 1e-6;
  if (!any) {
    lo = -1.0;
    hi = 1.0;
  } else if (hi - lo < kMinSpan) {  // constant V: centre it in a unit-wide panel
    lo -= 0.5;
    hi += 0.5;
  } else {
    constexpr double kMarginFraction = 0.05;  // keeps the extremes off the panel's border
    const double pad = kMarginFraction * (hi - lo);
    lo -= pad;
    hi += pad;
  }
}

}  // namespace

EpisodeResult render_episode(const std::vector<FrameInfo>& samples,
                             const sim::CartPoleParams& params, const EpisodeOptions& options,
                             const EpisodeProgress& progress) {
  options.render.validate();
  if (options.out_dir.empty()) throw UsageError("render: output directory is empty");
  if (options.video && (options.render.width % 2 != 0 || options.render.height % 2 != 0)) {
    throw UsageError("video needs even width and height (yuv420p), got " +
                     std::to_string(options.render.width) + "x" +
                     std::to_string(options.render.height));
  }
  if (!options.write_frames && !options.video) {
    throw UsageError("render: no frames and no video: nothing to write");
  }
  if (!(options.track_limit > 0.0)) throw UsageError("render: track_limit must be positive");
  const std::vector<FrameInfo> frames = resample_to_fps(samples, options.fps, options.seconds);

  EpisodeResult result;
  const auto start = std::chrono::steady_clock::now();
  ensure_directory(options.out_dir);
  Renderer renderer(options.render, params);
  FramePipelineOptions outputs;
  if (options.write_frames) outputs.frames_dir = options.out_dir;
  outputs.video = options.video;
  outputs.width = options.render.width;
  outputs.height = options.render.height;
  outputs.fps = options.fps;
  outputs.video_options = options.video_options;
  FramePipeline pipeline(outputs);

  SceneContext scene;
  scene.track_origin = options.track_origin.value_or(samples.front().state.x);
  scene.track_limit = options.track_limit;
  scene.camera_x = scene.track_origin;
  scene.action_max = options.action_max;
  scene.caption = options.caption;
  scene.action_label = options.action_label;
  scene.action_unit = options.action_unit;
  value_range(frames, scene.value_min, scene.value_max);
  CameraFollow camera(scene.track_origin);
  const double frame_dt = 1.0 / options.fps;
  const auto trace_len =
      static_cast<std::size_t>(std::max(1.0, std::round(options.trace_seconds * options.fps)));
  std::deque<double> trace;

  Image image;
  const int total = static_cast<int>(frames.size());
  for (int k = 0; k < total; ++k) {
    const FrameInfo& f = frames[static_cast<std::size_t>(k)];
    if (options.camera == CameraMode::Follow) {
      scene.camera_x = camera.update(f.state.x, k == 0 ? 0.0 : frame_dt);
    }
    if (f.has_value()) {
      trace.push_back(f.value);
      if (trace.size() > trace_len) trace.pop_front();
    }
    scene.value_trace.assign(trace.begin(), trace.end());
    renderer.render_into(f, scene, image);
    // Handed over whole; the empty Image left behind makes render_into allocate the next.
    pipeline.push(std::exchange(image, Image{}));
    if (progress) progress(k + 1, total);
  }
  write_file_atomic(options.out_dir / "episode.csv", format_episode_csv(frames));
  result.frames = total;
  result.render_s = seconds_since(start);
  const auto drain_start = std::chrono::steady_clock::now();
  pipeline.finish();
  result.encode_s = seconds_since(drain_start);
  return result;
}

}  // namespace cac::render
