// Rendered frames to disk and video off the render thread: a bounded queue per consumer, a PNG
// writer thread (DIR/frame_%05d.png in order) and an ffmpeg feeder thread (raw RGB on ffmpeg's
// stdin), so rendering, PNG encoding and x264 run at the same time.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "cac/render/image.h"
#include "cac/render/video.h"

namespace cac::render {

// printf pattern of the frame files, as ffmpeg's image2 demuxer reads them.
inline constexpr const char* kFramePattern = "frame_%05d.png";

// Frame file name for index k ("frame_00042.png").
std::string frame_file_name(int k);

struct FramePipelineOptions {
  std::optional<std::filesystem::path> frames_dir;  // PNG frames go here; none: no PNGs
  std::optional<std::filesystem::path> video;       // MP4 fed the raw frames; none: no video
  int width = 0;                                    // [px] of every frame
  int height = 0;                                   // [px]
  double fps = 50.0;                                // [frames/s] of the video
  VideoOptions video_options;
  // Frames each consumer may lag behind the renderer: absorbs the jitter between stages at
  // 0.9 MB per 640x480 frame; a full queue makes the renderer wait (bounded memory).
  std::size_t queue_frames = 8;
};

class FramePipeline {
 public:
  // Starts ffmpeg (if a video is asked for) and the consumer threads. Throws UsageError for
  // bad options (neither output, odd size with a video) and RuntimeFailure if ffmpeg cannot
  // start and no frames are written (with frames, that error waits for finish(), so the
  // frames are still all written, as when encoding after the fact).
  explicit FramePipeline(const FramePipelineOptions& options);
  // Without finish() (an error elsewhere): stops the threads and removes the unfinished video.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // Hands over the next frame; blocks while a queue is full. Throws RuntimeFailure if writing
  // a PNG failed, or if ffmpeg failed and there are no frames to go on writing.
  void push(Image frame);
  // Waits until every frame is written and the video encoded and in place. Call once. Throws
  // RuntimeFailure for a PNG failure, or ffmpeg's reason plus where the frames are.
  void finish();

 private:
  class Queue;
  void write_pngs();
  void feed_video();
  void stop_threads();
  void throw_if_failed();

  FramePipelineOptions options_;
  std::unique_ptr<Queue> png_queue_;
  std::unique_ptr<Queue> video_queue_;
  std::optional<VideoStream> video_;
  std::thread png_thread_;
  std::thread video_thread_;
  std::string png_error_;  // set by the PNG thread before it sets png_failed_
  std::atomic<bool> png_failed_{false};
  std::atomic<bool> video_failed_{false};  // ffmpeg stopped reading; finish() says why
  int pushed_ = 0;
  bool finished_ = false;
};

}  // namespace cac::render
