// The frame pipeline: each frame is shared (not copied) by the PNG and video queues. A consumer
// that fails abandons its queue, so the renderer never blocks on a stage that stopped reading.
#include "cac/render/frame_pipeline.h"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/render/png_io.h"

namespace cac::render {

std::string frame_file_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, kFramePattern, k);
  return buf;
}

// Single producer, single consumer, at most `capacity` frames waiting.
class FramePipeline::Queue {
 public:
  using Frame = std::shared_ptr<const Image>;
  explicit Queue(std::size_t capacity) : capacity_(capacity) {}

  // Blocks while full. Drops the frame if the consumer abandoned the queue.
  void push(Frame frame) {
    std::unique_lock lock(mutex_);
    not_full_.wait(lock, [&] { return abandoned_ || items_.size() < capacity_; });
    if (abandoned_) return;
    items_.push_back(std::move(frame));
    not_empty_.notify_one();
  }
  // Blocks while empty and open; nullptr once closed and drained, or abandoned.
  Frame pop() {
    std::unique_lock lock(mutex_);
    not_empty_.wait(lock, [&] { return abandoned_ || closed_ || !items_.empty(); });
    if (abandoned_ || items_.empty()) return nullptr;
    Frame f = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return f;
  }
  // No more frames: the consumer drains what is queued, then pop() gives nullptr.
  void close() {
    const std::lock_guard lock(mutex_);
    closed_ = true;
    not_empty_.notify_all();
  }
  // Nobody will read (or nothing more is wanted): drop everything and wake both sides.
  void abandon() {
    const std::lock_guard lock(mutex_);
    abandoned_ = true;
    items_.clear();
    not_empty_.notify_all();
    not_full_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable not_full_;
  std::condition_variable not_empty_;
  std::deque<Frame> items_;
  std::size_t capacity_;
  bool closed_ = false;
  bool abandoned_ = false;
};

FramePipeline::FramePipeline(const FramePipelineOptions& options) : options_(options) {
  if (!options_.frames_dir && !options_.video) {
    throw UsageError("frame pipeline: neither frames nor a video to write");
  }
  if (options_.width <= 0 || options_.height <= 0 || options_.queue_frames == 0) {
    throw UsageError("frame pipeline: frame size and queue length must be positive");
  }
  if (options_.frames_dir) {
    ensure_directory(*options_.frames_dir);
    png_queue_ = std::make_unique<Queue>(options_.queue_frames);
  }
  if (options_.video) {
    video_.emplace(*options_.video, options_.width, options_.height, options_.fps,
                   options_.video_options);
    if (video_->started()) {
      video_queue_ = std::make_unique<Queue>(options_.queue_frames);
    } else {
      if (!options_.frames_dir) video_->finish();  // throws why: nothing else to do
      video_failed_ = true;  // the frames still get written; finish() reports the video
    }
  }
  try {
    if (video_queue_) video_thread_ = std::thread(&FramePipeline::feed_video, this);
    if (png_queue_) png_thread_ = std::thread(&FramePipeline::write_pngs, this);
  } catch (...) {
    stop_threads();
    throw;
  }
}

FramePipeline::~FramePipeline() {
  if (!finished_) stop_threads();
  // video_ (destroyed after this body) removes an unfinished video's temp file.
}

void FramePipeline::write_pngs() {
  int k = 0;
  while (const Queue::Frame frame = png_queue_->pop()) {
    try {
      write_png(*options_.frames_dir / frame_file_name(k++), *frame);
    } catch (const std::exception& e) {
      png_error_ = e.what();
      png_failed_ = true;  // after png_error_: the atomic store publishes it
      png_queue_->abandon();
      return;
    }
  }
}

void FramePipeline::feed_video() {
  while (const Queue::Frame frame = video_queue_->pop()) {
    if (!video_->write(*frame)) {
      video_failed_ = true;
      video_queue_->abandon();
      return;
    }
  }
}

void FramePipeline::stop_threads() {
  if (png_queue_) png_queue_->abandon();
  if (video_queue_) video_queue_->abandon();
  if (png_thread_.joinable()) png_thread_.join();
  if (video_thread_.joinable()) video_thread_.join();
}

void FramePipeline::throw_if_failed() {
  if (png_failed_) throw RuntimeFailure(png_error_);
  if (video_failed_ && !options_.frames_dir) {
    stop_threads();
    finished_ = true;
    video_->finish();  // throws ffmpeg's reason: a stream that stopped reading is a failure
  }
}

void FramePipeline::push(Image frame) {
  if (finished_) throw RuntimeFailure("frame pipeline: push after finish");
  throw_if_failed();
  if (frame.width != options_.width || frame.height != options_.height) {
    throw RuntimeFailure("frame pipeline: frame " + std::to_string(pushed_) + " is " +
                         std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                         ", expected " + std::to_string(options_.width) + "x" +
                         std::to_string(options_.height));
  }
  const auto shared = std::make_shared<const Image>(std::move(frame));
  if (png_queue_) png_queue_->push(shared);
  if (video_queue_ && !video_failed_) video_queue_->push(shared);
  ++pushed_;
}

void FramePipeline::finish() {
  if (finished_) return;
  finished_ = true;
  if (png_queue_) png_queue_->close();
  if (video_queue_) video_queue_->close();
  if (png_thread_.joinable()) png_thread_.join();
  if (video_thread_.joinable()) video_thread_.join();
  if (png_failed_) throw RuntimeFailure(png_error_);
  if (!video_) return;
  try {
    video_->finish();
  } catch (const RuntimeFailure& e) {
    if (!options_.frames_dir) throw;
    throw RuntimeFailure(std::string(e.what()) + "; the frames are in " +
                         options_.frames_dir->string());
  }
}

}  // namespace cac::render
