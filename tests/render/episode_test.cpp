// The episode pipeline end to end at a small size: one PNG per frame at the video rate,
// episode.csv with one row per frame, identical bytes on a second run, errors before output,
// and the video-only mode (no PNGs).
#include "cac/render/episode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/fileio.h"
#include "cac/render/png_io.h"
#include "cac/render/trajectory_csv.h"
#include "temp_dir.h"

namespace cac::render {
namespace {

std::vector<FrameInfo> swing(double dt, double seconds) {
  std::vector<FrameInfo> s;
  for (int k = 0; k * dt <= seconds + 1e-9; ++k) {
    FrameInfo f;
    f.t = k * dt;
    f.state = {0.5 + 0.3 * f.t, 0.3, 0.2 * std::sin(3.0 * f.t), 0.6 * std::cos(3.0 * f.t)};
    f.value = std::cos(f.t);
    f.action = k % 2 == 0 ? 10.0 : -10.0;
    s.push_back(f);
  }
  return s;
}

EpisodeOptions small(const std::string& name) {
  EpisodeOptions o;
  o.render.width = 96;
  o.render.height = 64;
  o.render.msaa = 0;
  o.fps = 20.0;
  static const test_support::TempDir kRoot("episode");
  o.out_dir = kRoot.path() / name;
  std::filesystem::remove_all(o.out_dir);
  return o;
}

TEST(Episode, WritesFramesAndCsvAtTheFrameRate) {
  const EpisodeOptions o = small("basic");
  int calls = 0;
  const EpisodeResult r =
      render_episode(swing(0.01, 0.3), sim::CartPoleParams{}, o, [&](int done, int total) {
        ++calls;
        EXPECT_LE(done, total);
      });
  EXPECT_EQ(r.frames, 7);  // 0.3 s at 20 fps: t = 0, 0.05, ..., 0.3
  EXPECT_EQ(calls, 7);
  for (int k = 0; k < 7; ++k) EXPECT_TRUE(std::filesystem::exists(o.out_dir / frame_file_name(k)));
  EXPECT_FALSE(std::filesystem::exists(o.out_dir / frame_file_name(7)));
  const Image first = read_png(o.out_dir / frame_file_name(0));
  EXPECT_EQ(first.width, 96);
  EXPECT_EQ(first.height, 64);
  const auto rows = read_trajectory_csv(o.out_dir / "episode.csv");
  ASSERT_EQ(rows.size(), 7U);
  EXPECT_NEAR(rows[2].t, 0.1, 1e-12);
  EXPECT_NEAR(rows[2].state.x, 0.53, 1e-9);
}

TEST(Episode, SameEpisodeGivesIdenticalFiles) {
  EpisodeOptions a = small("det_a");
  EpisodeOptions b = small("det_b");
  render_episode(swing(0.02, 0.2), sim::CartPoleParams{}, a);
  render_episode(swing(0.02, 0.2), sim::CartPoleParams{}, b);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(read_file(a.out_dir / frame_file_name(k)), read_file(b.out_dir / frame_file_name(k)))
        << "frame " << k;
  }
  EXPECT_EQ(read_file(a.out_dir / "episode.csv"), read_file(b.out_dir / "episode.csv"));
}

TEST(Episode, OddSizeWithVideoFailsBeforeWriting) {
  EpisodeOptions o = small("odd");
  o.render.width = 95;
  o.video = o.out_dir / "v.mp4";
  EXPECT_THROW(render_episode(swing(0.02, 0.1), sim::CartPoleParams{}, o), UsageError);
  EXPECT_FALSE(std::filesystem::exists(o.out_dir));
}

// With frames they are all written before the failure; with --no-frames nothing but the
// directory is left. Never a video.
TEST(Episode, MissingFfmpegKeepsFramesOnlyWhenAskedFor) {
  for (const bool write_frames : {true, false}) {
    EpisodeOptions o = small(write_frames ? "noffmpeg" : "noframes_noffmpeg");
    o.write_frames = write_frames;
    o.video = o.out_dir / "v.mp4";
    o.video_options.ffmpeg = "cac-no-such-ffmpeg";
    EXPECT_THROW(render_episode(swing(0.02, 0.1), sim::CartPoleParams{}, o), RuntimeFailure);
    EXPECT_EQ(std::filesystem::exists(o.out_dir / frame_file_name(2)), write_frames);
    EXPECT_EQ(std::filesystem::exists(o.out_dir / "episode.csv"), write_frames);
    EXPECT_FALSE(std::filesystem::exists(o.out_dir / "v.mp4"));
  }
}

TEST(Episode, NoFramesNeedsAVideo) {
  EpisodeOptions o = small("noframes_novideo");
  o.write_frames = false;
  EXPECT_THROW(render_episode(swing(0.02, 0.1), sim::CartPoleParams{}, o), UsageError);
  EXPECT_FALSE(std::filesystem::exists(o.out_dir));
}

TEST(Episode, NoFramesWritesOnlyTheVideoAndCsv) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg not on PATH";
  EpisodeOptions o = small("noframes");
  o.write_frames = false;
  o.video = o.out_dir / "v.mp4";
  const EpisodeResult r = render_episode(swing(0.02, 0.2), sim::CartPoleParams{}, o);
  EXPECT_EQ(r.frames, 5);
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(o.out_dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"episode.csv", "v.mp4"}));
}

}  // namespace
}  // namespace cac::render
