// Renderer throughput at 640x480: render only vs render + PNG (fast zlib settings), with and
// without 4x MSAA, side by side; and the ffmpeg encode time of a 10 s, 50 fps episode.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "render/episode.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "render/video.h"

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

RenderOptions options(int msaa) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.msaa = msaa;
  return o;
}

void BM_RenderOnly(benchmark::State& state) {
  cac::render::Renderer renderer(options(static_cast<int>(state.range(0))), {});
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

// Renders the 500 frames once (not timed), then times ffmpeg alone.
void BM_EncodeVideo500Frames(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("cac_render_bench_episode_" + std::to_string(::getpid()));
  std::vector<FrameInfo> samples;
  for (int k = 0; k <= static_cast<int>(kEpisodeSeconds * kFps); ++k)
    samples.push_back(frame_at(k / kFps));
  cac::render::EpisodeOptions o;
  o.render = options(4);
  o.out_dir = dir;
  o.fps = kFps;
  const auto rendered = cac::render::render_episode(samples, {}, o);
  for (auto _ : state) {
    cac::render::encode_video(dir, cac::render::kFramePattern, kFps, dir / "episode.mp4");
  }
  state.counters["frames"] = rendered.frames;
  state.counters["episode_render_fps"] = rendered.frames / rendered.render_s;
  state.counters["mp4_kB"] =
      static_cast<double>(std::filesystem::file_size(dir / "episode.mp4")) / 1000.0;
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(BM_RenderOnly)
    ->Arg(0)
    ->Arg(4)
    ->ArgName("msaa")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RenderPng)
    ->Arg(0)
    ->Arg(4)
    ->ArgName("msaa")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PngEncodeOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EncodeVideo500Frames)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

BENCHMARK_MAIN();
