// ffmpeg as a child process (base/subprocess.h): the argument lists of the two input paths
// share one output half, and one finish step turns the child's exit into a rename or into a
// one-line error with the temp file removed.
#include "cac/render/video.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/base/output.h"

namespace cac::render {

namespace {

constexpr std::size_t kIhdrEnd = 24;  // 8 signature + 4 length + 4 "IHDR" + 4 width + 4 height
constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr std::size_t kPatternBytes = 4096;  // longest first-frame path the pattern may give

std::uint32_t big_endian_u32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// The pattern is used as a printf format (by us and by ffmpeg): allow exactly one integer
// conversion such as %05d and nothing else, so a stray %s can never reach snprintf.
bool valid_frame_pattern(const std::string& pattern) {
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    std::size_t j = i + 1;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') ++j;
    if (j >= pattern.size() || pattern[j] != 'd') return false;
    ++conversions;
    i = j;
  }
  return conversions == 1;
}

void check_fps(double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw UsageError("video fps " + format_double(fps) + " must be positive");
  }
}

void check_even_size(int w, int h) {
  if (w <= 0 || h <= 0 || w % 2 != 0 || h % 2 != 0) {
    throw UsageError("video needs even width and height (yuv420p), frames are " +
                     std::to_string(w) + "x" + std::to_string(h));
  }
}

// A path as ffmpeg's file: URL: never an option (a leading '-'), a protocol ("http:", "pipe:")
// or, with `pattern`, a second frame number ('%' doubled, as ffmpeg's image reader wants it).
std::string file_url(const std::string& path, bool pattern = false) {
  std::string out = "file:";
  for (const char c : path) {
    out += c;
    if (pattern && c == '%') out += '%';
  }
  return out;
}

// `input` are ffmpeg's input options ending in "-i SOURCE"; the output half is common.
std::vector<std::string> ffmpeg_argv(const VideoOptions& o, std::vector<std::string> input,
                                     const std::filesystem::path& tmp) {
  std::vector<std::string> argv = {o.ffmpeg, "-hide_banner", "-loglevel",
                                   "error",  "-nostdin",     "-y"};
  argv.insert(argv.end(), input.begin(), input.end());
  const std::vector<std::string> output = {
      "-c:v",
      "libx264",
      "-pix_fmt",
      "yuv420p",
      "-crf",
      std::to_string(o.crf),
      "-movflags",
      "+faststart",
      "-f",
      "mp4",  // the temp name has no .mp4 extension to infer the format from
      file_url(tmp.string())};
  argv.insert(argv.end(), output.begin(), output.end());
  return argv;
}

// The one-line reason of a failed run.
std::string failure_message(const std::string& program, const ProcessExit& exit) {
  if (!exit.started) {
    return "cannot run '" + program + "' (" + exit.reason + "): install ffmpeg to encode video";
  }
  return program + " failed (" + exit.reason + ")";
}

// After the child ended: the temp file becomes the video (by the output rule), or goes away
// with the reason thrown. `failure` is "" for a good run, else the one-line reason.
void finish_encode(const std::string& failure, const std::filesystem::path& tmp,
                   const std::filesystem::path& out, const VideoOptions& o) {
  if (!failure.empty()) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw RuntimeFailure(failure);
  }
  commit_output(o.flag, out, tmp, o.overwrite);
}

// Checks the arguments before anything is spawned.
std::vector<std::string> raw_input_argv(const std::filesystem::path& tmp, int w, int h, double fps,
                                        const VideoOptions& o) {
  check_fps(fps);
  check_even_size(w, h);
  return ffmpeg_argv(
      o,
      {"-f", "rawvideo", "-pix_fmt", "rgb24", "-s", std::to_string(w) + "x" + std::to_string(h),
       "-framerate", format_double(fps), "-i", "-"},
      tmp);
}

}  // namespace

std::pair<int, int> png_size(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path.string() + ": cannot open frame");
  unsigned char head[kIhdrEnd] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  if (in.gcount() != static_cast<std::streamsize>(sizeof head) ||
      std::memcmp(head, kPngSignature, sizeof kPngSignature) != 0 ||
      std::memcmp(head + 12, "IHDR", 4) != 0) {
    throw UsageError(path.string() + ": not a PNG file");
  }
  return {static_cast<int>(big_endian_u32(head + 16)), static_cast<int>(big_endian_u32(head + 20))};
}

void encode_video(const std::filesystem::path& frames_dir, const std::string& pattern, double fps,
                  const std::filesystem::path& out_mp4, const VideoOptions& options) {
  check_fps(fps);
  if (!valid_frame_pattern(pattern)) {
    throw UsageError("video frame pattern '" + pattern + "' must hold exactly one %d (e.g. %05d)");
  }
  char first[kPatternBytes];
  std::snprintf(first, sizeof first, pattern.c_str(), 0);  // NOLINT: pattern validated above
  const auto [w, h] = png_size(frames_dir / first);
  check_even_size(w, h);
  const std::filesystem::path tmp = output_temp_path(options.flag, out_mp4, options.overwrite);
  // The folder's '%' doubled, the pattern's own conversion kept.
  const std::string input =
      file_url(frames_dir.string(), true) + (frames_dir.empty() ? "" : "/") + pattern;
  const ProcessExit exit =
      run_process(ffmpeg_argv(options, {"-framerate", format_double(fps), "-i", input}, tmp));
  finish_encode(exit.ok() ? ""
                          : failure_message(options.ffmpeg, exit) + "; the frames are in " +
                                frames_dir.string(),
                tmp, out_mp4, options);
}

VideoStream::VideoStream(const std::filesystem::path& out_mp4, int width, int height, double fps,
                         const VideoOptions& options)
    : out_(out_mp4),
      tmp_(output_temp_path(options.flag, out_mp4, options.overwrite)),
      options_(options),
      width_(width),
      height_(height),
      process_(raw_input_argv(tmp_, width, height, fps, options), Subprocess::Stdin::Pipe),
      started_(process_.running()) {}

VideoStream::~VideoStream() {
  if (finished_) return;
  process_.wait();
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

bool VideoStream::write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw RuntimeFailure("video frame is " + std::to_string(frame.width) + "x" +
                         std::to_string(frame.height) + ", the stream is " +
                         std::to_string(width_) + "x" + std::to_string(height_));
  }
  if (broken_) return false;
  broken_ = !process_.write_stdin(frame.rgb.data(), frame.rgb.size());
  return !broken_;
}

void VideoStream::finish() {
  if (finished_) return;
  finished_ = true;
  const ProcessExit exit = process_.wait();
  std::string failure;
  if (!exit.ok()) {
    failure = failure_message(options_.ffmpeg, exit);
  } else if (broken_) {
    failure = options_.ffmpeg + " stopped reading frames before the end";
  }
  finish_encode(failure, tmp_, out_, options_);
}

}  // namespace cac::render
