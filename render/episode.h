// A whole episode to disk: frames at the video rate as DIR/frame_00000.png ... (optional when
// there is a video), the per-frame DIR/episode.csv, and optionally an MP4. The one call
// `cac render` makes, whatever produced the trajectory (a policy roll-out or a CSV file).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cac/render/frame_info.h"
#include "cac/render/frame_pipeline.h"
#include "cac/render/renderer.h"
#include "cac/render/video.h"
#include "cac/sim/cartpole_types.h"

namespace cac::render {

enum class CameraMode { Follow, Fixed };

struct EpisodeOptions {
  RenderOptions render;           // image size, MSAA, overlay
  std::filesystem::path out_dir;  // created if missing
  double fps = 50.0;              // [frames/s] of the frames and the video
  double seconds = 0.0;           // [s] render at most this much; <= 0: the whole trajectory
  CameraMode camera = CameraMode::Follow;
  double track_limit = 2.4;                    // [m] failure distance from the track origin
  std::optional<double> track_origin;          // [m] none: the first sample's x (relative track)
  double action_max = 10.0;                    // |action| that fills the bar, in action_unit
  double trace_seconds = 4.0;                  // [s] of V history in the overlay's trace
  std::string caption;                         // optional top-right label
  std::string action_label = "F";              // "F" force [N] or "A" acceleration [m/s^2]
  std::string action_unit = "N";               // the overlay's unit: "N" or "M/S^2"
  std::optional<std::filesystem::path> video;  // MP4 to encode, if any
  bool write_frames = true;                    // false: no PNGs (needs a video)
  VideoOptions video_options;
};

// PNG writing and x264 run alongside the rendering, so the two times add up to the total.
struct EpisodeResult {
  int frames = 0;
  double render_s = 0.0;  // wall time until the last frame was handed over [s]
  double encode_s = 0.0;  // wall time after that until the frames and video were done [s]
};

// Called after each frame with (frames done, frames total), e.g. for a progress line.
using EpisodeProgress = std::function<void(int, int)>;

// Resamples `samples` (any dt, strictly increasing t; the track origin is options.track_origin,
// else the first sample's x) to options.fps, renders every frame and hands it to a FramePipeline
// (PNGs and the video written on other threads while the next frames render), then writes
// episode.csv. Throws UsageError for bad options or samples (before writing anything),
// RuntimeFailure for GL, I/O or ffmpeg failure (frames already written stay; no partial video is
// left).
EpisodeResult render_episode(const std::vector<FrameInfo>& samples,
                             const sim::CartPoleParams& params, const EpisodeOptions& options,
                             const EpisodeProgress& progress = {});

}  // namespace cac::render
