// Video encoding: argument checks before ffmpeg runs, a clear error when ffmpeg is missing
// (frames untouched), and real encodes when ffmpeg is installed: from PNG files, and from raw
// frames on a pipe, which must give the same picture.
#include "cac/render/video.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/base/subprocess.h"
#include "cac/render/png_io.h"
#include "temp_dir.h"

namespace cac::render {
namespace {

// Flat frames (every byte k * 40) unless `pattern` is set: then a gradient with a moving bar,
// a picture in which a flipped, shifted or channel-swapped frame would show.
Image test_frame(int k, int w, int h, bool pattern) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      const bool bar = pattern && std::abs(x - 4 * k - 8) < 4;
      p[0] = static_cast<std::uint8_t>(pattern ? (bar ? 250 : 4 * x) : k * 40);
      p[1] = static_cast<std::uint8_t>(pattern ? 5 * y : k * 40);
      p[2] = static_cast<std::uint8_t>(pattern ? (bar ? 20 : 200) : k * 40);
    }
  }
  return img;
}

std::filesystem::path frames_dir(const std::string& name, int w, int h, int count,
                                 bool pattern = false) {
  static const test_support::TempDir root("video");
  const auto dir = root.path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (int k = 0; k < count; ++k) {
    char file[32];
    std::snprintf(file, sizeof file, "frame_%05d.png", k);
    write_png(dir / file, test_frame(k, w, h, pattern));
  }
  return dir;
}

bool ffmpeg_installed() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

// All frames of a video decoded to top-down rgb24 bytes.
std::string decode_rgb(const std::filesystem::path& mp4) {
  const auto out = mp4.parent_path() / (mp4.stem().string() + ".rgb");
  const ProcessExit e =
      run_process({"ffmpeg", "-hide_banner", "-loglevel", "error", "-nostdin", "-y", "-i",
                   mp4.string(), "-f", "rawvideo", "-pix_fmt", "rgb24", out.string()});
  EXPECT_TRUE(e.ok()) << e.reason;
  return read_file(out);
}

std::string message_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Video, PngSizeReadsHeader) {
  const auto dir = frames_dir("size", 34, 22, 1);
  EXPECT_EQ(png_size(dir / "frame_00000.png"), (std::pair{34, 22}));
  EXPECT_THROW(png_size(dir / "missing.png"), UsageError);
}

TEST(Video, OddSizeIsUsageError) {
  const auto dir = frames_dir("odd", 33, 22, 1);
  EXPECT_THROW(encode_video(dir, "frame_%05d.png", 25.0, dir / "out.mp4"), UsageError);
}

TEST(Video, BadArgumentsAreUsageErrors) {
  const auto dir = frames_dir("args", 32, 22, 1);
  EXPECT_THROW(encode_video(dir, "frame_%05d.png", 0.0, dir / "out.mp4"), UsageError);
  EXPECT_THROW(encode_video(dir, "frame_%s.png", 25.0, dir / "out.mp4"), UsageError);
  EXPECT_THROW(encode_video(dir, "frame.png", 25.0, dir / "out.mp4"), UsageError);
  EXPECT_THROW(encode_video(dir / "nowhere", "frame_%05d.png", 25.0, dir / "out.mp4"), UsageError);
}

TEST(Video, MissingFfmpegIsClearRuntimeFailure) {
  const auto dir = frames_dir("noffmpeg", 32, 22, 2);
  VideoOptions o;
  o.ffmpeg = "cac-no-such-ffmpeg";
  const std::string msg =
      message_of([&] { encode_video(dir, "frame_%05d.png", 25.0, dir / "out.mp4", o); });
  EXPECT_NE(msg.find("cac-no-such-ffmpeg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("frames are in"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.mp4"));
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_00001.png"));
}

TEST(Video, FfmpegFailureReportsItsError) {
  const auto dir = frames_dir("fail", 32, 22, 1);
  VideoOptions o;
  o.ffmpeg = "false";  // exits 1 without output
  const std::string msg =
      message_of([&] { encode_video(dir, "frame_%05d.png", 25.0, dir / "out.mp4", o); });
  EXPECT_NE(msg.find("exit 1"), std::string::npos) << msg;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.mp4"));
}

TEST(Video, EncodesFramesWhenFfmpegIsInstalled) {
  if (!ffmpeg_installed()) GTEST_SKIP() << "ffmpeg not on PATH";
  const auto dir = frames_dir("encode", 64, 48, 5);
  encode_video(dir, "frame_%05d.png", 25.0, dir / "sub dir" / "out.mp4");  // space: no shell
  EXPECT_GT(std::filesystem::file_size(dir / "sub dir" / "out.mp4"), 100U);
}

TEST(VideoStream, BadArgumentsAreUsageErrors) {
  const auto dir = frames_dir("stream_args", 32, 22, 0);
  EXPECT_THROW(VideoStream(dir / "v.mp4", 33, 22, 25.0), UsageError);
  EXPECT_THROW(VideoStream(dir / "v.mp4", 32, 0, 25.0), UsageError);
  EXPECT_THROW(VideoStream(dir / "v.mp4", 32, 22, 0.0), UsageError);
}

TEST(VideoStream, MissingFfmpegIsNotStartedAndFinishSaysWhy) {
  const auto dir = frames_dir("stream_noffmpeg", 32, 22, 0);
  VideoOptions o;
  o.ffmpeg = "cac-no-such-ffmpeg";
  VideoStream v(dir / "v.mp4", 32, 22, 25.0, o);
  EXPECT_FALSE(v.started());
  EXPECT_FALSE(v.write(test_frame(0, 32, 22, true)));
  const std::string msg = message_of([&] { v.finish(); });
  EXPECT_NE(msg.find("cannot run 'cac-no-such-ffmpeg'"), std::string::npos) << msg;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(VideoStream, WrongFrameSizeIsRejected) {
  const auto dir = frames_dir("stream_size", 32, 22, 0);
  VideoOptions o;
  o.ffmpeg = "cac-no-such-ffmpeg";  // the size check comes first
  VideoStream v(dir / "v.mp4", 32, 22, 25.0, o);
  EXPECT_THROW(v.write(test_frame(0, 34, 22, true)), RuntimeFailure);
}

// The pipe carries the Image's top-down rows as they are: the same frames through both paths
// reach x264 as the same yuv420p pictures, so the decoded videos agree.
TEST(VideoStream, PipeGivesThePictureOfThePngPath) {
  if (!ffmpeg_installed()) GTEST_SKIP() << "ffmpeg not on PATH";
  constexpr int kW = 64, kH = 48, kFrames = 6;
  const auto dir = frames_dir("stream_same", kW, kH, kFrames, true);
  encode_video(dir, "frame_%05d.png", 25.0, dir / "png.mp4");
  {
    VideoStream v(dir / "pipe.mp4", kW, kH, 25.0);
    for (int k = 0; k < kFrames; ++k) ASSERT_TRUE(v.write(test_frame(k, kW, kH, true)));
    v.finish();
  }
  const std::string a = decode_rgb(dir / "png.mp4");
  const std::string b = decode_rgb(dir / "pipe.mp4");
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kW) * kH * 3 * kFrames);
  ASSERT_EQ(a.size(), b.size());
  int max_diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    max_diff = std::max(max_diff, std::abs(static_cast<int>(static_cast<std::uint8_t>(a[i])) -
                                           static_cast<int>(static_cast<std::uint8_t>(b[i]))));
  }
  EXPECT_EQ(max_diff, 0);
  // And the decoded picture is the frame itself, not flipped or with its channels swapped.
  const std::string first = a.substr(0, static_cast<std::size_t>(kW) * kH * 3);
  const Image want = test_frame(0, kW, kH, true);
  long long err = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    err += std::abs(static_cast<int>(static_cast<std::uint8_t>(first[i])) - want.rgb[i]);
  }
  constexpr double kCodecNoise = 6.0;  // mean |error| per byte of crf 20 on a sharp test card
  EXPECT_LT(static_cast<double>(err) / static_cast<double>(first.size()), kCodecNoise);
  EXPECT_FALSE(std::filesystem::exists(dir / ("pipe.mp4.tmp." + std::to_string(::getpid()))));
}

}  // namespace
}  // namespace cac::render
