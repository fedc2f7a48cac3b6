// H.264 MP4 by running ffmpeg (base/subprocess.h: an argv array, no shell; every path given as
// a file: URL, so none is read as an option, a protocol or a pattern), from numbered PNG frames
// on disk or from raw RGB frames piped to its stdin; the video is written whole (temp file, then
// base/output.h's commit: a rename, or a copy into a stream such as /dev/stdout), so a failed or
// interrupted encode never leaves a half video behind.
#pragma once

#include <filesystem>
#include <string>
#include <utility>

#include "cac/base/subprocess.h"
#include "cac/render/image.h"

namespace cac::render {

struct VideoOptions {
  std::string ffmpeg = "ffmpeg";  // program, looked up on PATH
  int crf = 20;                   // x264 quality: visually lossless for this flat-shaded scene
  // The video's path follows the output rule of a path a flag names (base/output.h): `flag`
  // names it in messages; an existing file is replaced only with `overwrite`.
  std::string flag = "--video";
  bool overwrite = false;
};

// Runs `ffmpeg -y -framerate FPS -i file:DIR/PATTERN -c:v libx264 -pix_fmt yuv420p -crf CRF
// -movflags +faststart -f mp4 file:TEMP`. `pattern` is printf-style, e.g. "frame_%05d.png".
// Throws UsageError for fps <= 0, a missing first frame, an odd frame width or height
// (yuv420p needs both even) or an output the rule refuses; RuntimeFailure if ffmpeg is missing
// or fails, with its last error line and where the frames are. The frames are never touched.
void encode_video(const std::filesystem::path& frames_dir, const std::string& pattern, double fps,
                  const std::filesystem::path& out_mp4, const VideoOptions& options = {});

// An encode fed frame by frame: ffmpeg reads top-down rgb24 frames of one size from its stdin
// (`-f rawvideo -pix_fmt rgb24 -s WxH -framerate FPS -i -`), then encodes as encode_video
// does, so the same frames give the same picture through either path.
class VideoStream {
 public:
  // Starts ffmpeg. Throws UsageError for fps <= 0 or an odd or non-positive size. If ffmpeg
  // cannot be started the stream is not started() and finish() throws the reason.
  VideoStream(const std::filesystem::path& out_mp4, int width, int height, double fps,
              const VideoOptions& options = {});
  // Unfinished (an error elsewhere): ends ffmpeg's input, waits for it, removes the temp file.
  ~VideoStream();
  VideoStream(const VideoStream&) = delete;
  VideoStream& operator=(const VideoStream&) = delete;

  bool started() const { return started_; }
  // Sends one frame (exactly width x height). False if ffmpeg has gone: finish() says why.
  bool write(const Image& frame);
  // Ends the input, waits for ffmpeg and renames the video into place. Call once. Throws
  // RuntimeFailure with ffmpeg's one-line reason (the temp file removed).
  void finish();

 private:
  std::filesystem::path out_;
  std::filesystem::path tmp_;
  VideoOptions options_;
  int width_;
  int height_;
  Subprocess process_;
  bool started_ = false;
  bool broken_ = false;  // a write failed: even an exit 0 is then no complete video
  bool finished_ = false;
};

// Width and height from a PNG's header (IHDR) without decoding it. Throws UsageError naming
// the path if it is missing or not a PNG.
std::pair<int, int> png_size(const std::filesystem::path& path);

}  // namespace cac::render
