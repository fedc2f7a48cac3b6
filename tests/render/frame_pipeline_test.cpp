// The frame pipeline: PNGs byte-identical to write_png and in order, the video fed the same
// frames, and every failure (bad options, a PNG that cannot be written, ffmpeg missing, failing
// or leaving early) a RuntimeFailure with no temp file left and the frames kept.
#include "cac/render/frame_pipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/render/png_io.h"
#include "temp_dir.h"

namespace cac::render {
namespace {

constexpr int kW = 32;
constexpr int kH = 24;

// A frame whose every byte depends on its index and position, so order and content show.
Image numbered_frame(int k, int w = kW, int h = kH) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgb.size(); ++i) {
    img.rgb[i] = static_cast<std::uint8_t>((i * 7 + static_cast<std::size_t>(k) * 31) % 251);
  }
  return img;
}

std::filesystem::path fresh_dir(const std::string& name) {
  static const test_support::TempDir root("frame_pipeline");
  const auto dir = root.path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

FramePipelineOptions frames_only(const std::filesystem::path& dir) {
  FramePipelineOptions o;
  o.frames_dir = dir;
  o.width = kW;
  o.height = kH;
  o.fps = 25.0;
  o.queue_frames = 2;  // small, so the producer really waits on the consumers
  return o;
}

std::string message_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const RuntimeFailure& e) {
    return e.what();
  }
  return "";
}

int files_in(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

bool ffmpeg_installed() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

TEST(FramePipeline, PngsAreTheFramesInOrderByteForByte) {
  const auto dir = fresh_dir("pngs");
  constexpr int kFrames = 20;
  {
    FramePipeline p(frames_only(dir));
    for (int k = 0; k < kFrames; ++k) p.push(numbered_frame(k));
    p.finish();
  }
  for (int k = 0; k < kFrames; ++k) {
    EXPECT_EQ(read_file(dir / frame_file_name(k)), encode_png(numbered_frame(k))) << k;
  }
  EXPECT_EQ(files_in(dir), kFrames);  // no temp files left
}

TEST(FramePipeline, BadOptionsAreUsageErrors) {
  FramePipelineOptions none;
  none.width = kW;
  none.height = kH;
  EXPECT_THROW(FramePipeline{none}, UsageError);
  FramePipelineOptions zero = frames_only(fresh_dir("zero"));
  zero.queue_frames = 0;
  EXPECT_THROW(FramePipeline{zero}, UsageError);
  FramePipelineOptions odd = frames_only(fresh_dir("odd"));
  odd.width = kW + 1;
  odd.video = fresh_dir("odd") / "v.mp4";
  EXPECT_THROW(FramePipeline{odd}, UsageError);
}

TEST(FramePipeline, WrongSizeFrameIsRejected) {
  FramePipeline p(frames_only(fresh_dir("size")));
  EXPECT_THROW(p.push(numbered_frame(0, kW, kH + 2)), RuntimeFailure);
}

TEST(FramePipeline, PngFailureStopsThePipelineNamingTheFile) {
  const auto dir = fresh_dir("pngfail");
  std::filesystem::create_directory(dir / frame_file_name(3));  // the rename onto it fails
  const std::string msg = message_of([&] {
    FramePipeline p(frames_only(dir));
    for (int k = 0; k < 50; ++k) p.push(numbered_frame(k));
    p.finish();
  });
  EXPECT_NE(msg.find(frame_file_name(3)), std::string::npos) << msg;
  EXPECT_TRUE(std::filesystem::exists(dir / frame_file_name(2)));
}

TEST(FramePipeline, MissingFfmpegWithoutFramesFailsAtOnce) {
  const auto dir = fresh_dir("noffmpeg");
  FramePipelineOptions o;
  o.video = dir / "v.mp4";
  o.width = kW;
  o.height = kH;
  o.video_options.ffmpeg = "cac-no-such-ffmpeg";
  const std::string msg = message_of([&] { FramePipeline p(o); });
  EXPECT_NE(msg.find("cac-no-such-ffmpeg"), std::string::npos) << msg;
  EXPECT_EQ(files_in(dir), 0);
}

TEST(FramePipeline, MissingFfmpegWithFramesWritesThemAllThenSaysWhere) {
  const auto dir = fresh_dir("noffmpeg_frames");
  FramePipelineOptions o = frames_only(dir);
  o.video = dir / "v.mp4";
  o.video_options.ffmpeg = "cac-no-such-ffmpeg";
  FramePipeline p(o);
  for (int k = 0; k < 5; ++k) p.push(numbered_frame(k));
  const std::string msg = message_of([&] { p.finish(); });
  EXPECT_NE(msg.find("cac-no-such-ffmpeg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the frames are in " + dir.string()), std::string::npos) << msg;
  EXPECT_EQ(files_in(dir), 5);  // the frames, no video, no temp file
}

// "false" exits 1 at once and "true" exits 0 without reading: both are failures, whether
// noticed at a push or at finish, and neither leaves a video or a temp file.
TEST(FramePipeline, FfmpegThatFailsOrStopsReadingIsAFailure) {
  for (const std::string program : {"false", "true"}) {
    const auto dir = fresh_dir("fail_" + program);
    FramePipelineOptions o;
    o.video = dir / "v.mp4";
    constexpr int kBig = 320;  // frames larger than a pipe buffer, so a write must fail
    o.width = kBig;
    o.height = kBig;
    o.video_options.ffmpeg = program;
    const std::string msg = message_of([&] {
      FramePipeline p(o);
      for (int k = 0; k < 20; ++k) p.push(numbered_frame(k, kBig, kBig));
      p.finish();
    });
    EXPECT_NE(msg.find(program), std::string::npos) << msg;
    const std::string why = program == "false" ? "exit 1" : "stopped reading";
    EXPECT_NE(msg.find(why), std::string::npos) << msg;
    EXPECT_EQ(files_in(dir), 0) << program;
  }
}

TEST(FramePipeline, AbandonedPipelineLeavesNoVideo) {
  if (!ffmpeg_installed()) GTEST_SKIP() << "ffmpeg not on PATH";
  const auto dir = fresh_dir("abandon");
  FramePipelineOptions o = frames_only(dir);
  o.video = dir / "v.mp4";
  {
    FramePipeline p(o);
    for (int k = 0; k < 3; ++k) p.push(numbered_frame(k));
  }  // no finish(): as when rendering throws
  EXPECT_FALSE(std::filesystem::exists(dir / "v.mp4"));
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path();
  }
}

TEST(FramePipeline, VideoOnlyWritesJustTheVideo) {
  if (!ffmpeg_installed()) GTEST_SKIP() << "ffmpeg not on PATH";
  const auto dir = fresh_dir("video_only");
  FramePipelineOptions o;
  o.video = dir / "v.mp4";
  o.width = kW;
  o.height = kH;
  FramePipeline p(o);
  for (int k = 0; k < 10; ++k) p.push(numbered_frame(k));
  p.finish();
  EXPECT_GT(std::filesystem::file_size(dir / "v.mp4"), 100U);
  EXPECT_EQ(files_in(dir), 1);
}

}  // namespace
}  // namespace cac::render
