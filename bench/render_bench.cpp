// Where the time of `cac render` goes at 640x480, side by side: render only (MSAA, shadows and
// overlay toggled; MSAA over the whole frame or around the edges only), PNG encode, x264 fed PNG
// files vs raw frames on a pipe, and whole 10 s, 50 fps episodes through render_episode (frames +
// video, frames only, video only).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "../tests/render/temp_dir.h"
#include "cac/render/episode.h"
#include "cac/render/png_io.h"
#include "cac/render/renderer.h"
#include "cac/render/video.h"

namespace {

using cac::render::FrameInfo;
using cac::render::Image;
using cac::render::RenderOptions;
using cac::render::SceneContext;

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kFps = 50.0;
constexpr double kEpisodeSeconds = 10.0;  // 500 frames, the default of `cac render`

// A swinging, drifting episode so consecutive frames differ like a real one.
FrameInfo frame_at(double t) {
  FrameInfo f;
  f.t = t;
  f.state = {0.8 * std::sin(0.5 * t), 0.4 * std::cos(0.5 * t), 0.15 * std::sin(3.0 * t), 0.0};
  f.value = std::cos(t);
  f.action = 10.0 * std::sin(7.0 * t);
  return f;
}

SceneContext scene_with_trace() {
  SceneContext s;
  for (int k = 0; k < 200; ++k) s.value_trace.push_back(std::cos(0.02 * k));
  return s;
}

RenderOptions options(int msaa, bool shadows = true, bool overlay = true) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.msaa = msaa;
  o.shadows = shadows;
  o.overlay = overlay;
  return o;
}

std::vector<FrameInfo> episode_samples() {
  std::vector<FrameInfo> samples;
  for (int k = 0; k <= static_cast<int>(kEpisodeSeconds * kFps); ++k) {
    samples.push_back(frame_at(k / kFps));
  }
  return samples;
}

// The episode's 501 PNG frames, rendered once per process (not timed) into a scratch dir.
const std::filesystem::path& rendered_episode() {
  static const cac::render::test_support::TempDir dir("bench_episode");
  static const bool rendered = [] {
    cac::render::EpisodeOptions o;
    o.render = options(4);
    o.out_dir = dir.path();
    o.fps = kFps;
    cac::render::render_episode(episode_samples(), {}, o);
    return true;
  }();
  (void)rendered;
  return dir.path();
}

// Args: msaa, shadows (0/1), overlay (0/1).
void BM_RenderOnly(benchmark::State& state) {
  cac::render::Renderer renderer(
      options(static_cast<int>(state.range(0)), state.range(1) != 0, state.range(2) != 0), {});
  const SceneContext scene = scene_with_trace();
  Image image;
  int k = 0;
  for (auto _ : state) {
    renderer.render_into(frame_at(k++ / kFps), scene, image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The anti-aliasing choices at full settings (shadows, overlay). Args: msaa, edges only (0/1).
// Process CPU time, so llvmpipe's rasteriser threads count: on 2 shared cores that, not the
// wall time, is what the encoder has to share.
void BM_RenderAntiAliasing(benchmark::State& state) {
  RenderOptions o = options(static_cast<int>(state.range(0)));
  o.msaa_edges_only = state.range(1) != 0;
  cac::render::Renderer renderer(o, {});
  const SceneContext scene = scene_with_trace();
  Image image;
  int k = 0;
  for (auto _ : state) {
    renderer.render_into(frame_at(k++ / kFps), scene, image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderPng(benchmark::State& state) {
  cac::render::Renderer renderer(options(static_cast<int>(state.range(0))), {});
  const SceneContext scene = scene_with_trace();
  const auto path = std::filesystem::temp_directory_path() /
                    ("cac_render_bench_frame_" + std::to_string(::getpid()) + ".png");
  Image image;
  int k = 0;
  for (auto _ : state) {
    renderer.render_into(frame_at(k++ / kFps), scene, image);
    cac::render::write_png(path, image);
  }
  std::filesystem::remove(path);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PngEncodeOnly(benchmark::State& state) {
  cac::render::Renderer renderer(options(4), {});
  const Image image = renderer.render(frame_at(1.0), scene_with_trace());
  std::size_t bytes = 0;
  for (auto _ : state) bytes = cac::render::encode_png(image).size();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0;
}

// The old path's encode: ffmpeg decoding the 501 PNG files, then x264.
void BM_EncodeVideoFromPngs(benchmark::State& state) {
  const auto& dir = rendered_episode();
  const auto mp4 = dir / "png_path.mp4";
  for (auto _ : state) {
    cac::render::encode_video(dir, cac::render::kFramePattern, kFps, mp4);
  }
  state.counters["mp4_kB"] = static_cast<double>(std::filesystem::file_size(mp4)) / 1000.0;
}

// The pipe path's encode alone: the same 501 frames, already in memory, streamed raw.
void BM_EncodeVideoFromPipe(benchmark::State& state) {
  const auto& dir = rendered_episode();
  std::vector<Image> frames;
  for (int k = 0; k <= static_cast<int>(kEpisodeSeconds * kFps); ++k) {
    frames.push_back(cac::render::read_png(dir / cac::render::frame_file_name(k)));
  }
  const auto mp4 = dir / "pipe_path.mp4";
  for (auto _ : state) {
    cac::render::VideoStream video(mp4, kWidth, kHeight, kFps);
    for (const Image& f : frames) video.write(f);
    video.finish();
  }
  state.counters["mp4_kB"] = static_cast<double>(std::filesystem::file_size(mp4)) / 1000.0;
}

// A whole episode (501 frames, 4x MSAA) through render_episode. Arg: 0 frames only, 1 frames
// and video (the default `cac render --video`), 2 video only (`--no-frames`).
void BM_Episode(benchmark::State& state) {
  static const cac::render::test_support::TempDir dir("bench_pipeline");
  const std::vector<FrameInfo> samples = episode_samples();
  cac::render::EpisodeOptions o;
  o.render = options(4);
  o.out_dir = dir.path();
  o.fps = kFps;
  o.write_frames = state.range(0) != 2;
  if (state.range(0) != 0) o.video = dir.path() / "episode.mp4";
  cac::render::EpisodeResult r;
  for (auto _ : state) r = cac::render::render_episode(samples, {}, o);
  state.counters["render_s"] = r.render_s;
  state.counters["drain_s"] = r.encode_s;
}

}  // namespace

BENCHMARK(BM_RenderOnly)
    ->Args({4, 1, 1})
    ->Args({0, 1, 1})
    ->Args({4, 0, 1})
    ->Args({4, 1, 0})
    ->Args({4, 0, 0})
    ->Args({0, 0, 0})
    ->ArgNames({"msaa", "shadows", "overlay"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RenderAntiAliasing)
    ->Args({4, 0})
    ->Args({4, 1})
    ->Args({0, 0})
    ->ArgNames({"msaa", "edges"})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_RenderPng)
    ->Arg(0)
    ->Arg(4)
    ->ArgName("msaa")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PngEncodeOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodeVideoFromPngs)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_EncodeVideoFromPipe)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_Episode)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("mode")
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

BENCHMARK_MAIN();
