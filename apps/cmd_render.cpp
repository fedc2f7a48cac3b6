// `cac render`: frames (PNG), episode.csv and optionally an MP4 of a cart-pole episode (with
// --no-frames only the MP4 and episode.csv). The command line only: the episode comes from
// --policy (tasks/presets/policy_task.h finds its task, tasks/cartpole/policy_rollout.h rolls it
// out) or from --trajectory (a CSV); both end in render_samples(), which takes the trajectory.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cac/apps/cli_util.h"
#include "cac/apps/commands.h"
#include "cac/apps/task_help.h"
#include "cac/base/error.h"
#include "cac/base/excerpt.h"
#include "cac/base/interrupt.h"
#include "cac/base/number.h"
#include "cac/base/output.h"
#include "cac/core/agent.h"
#include "cac/render/episode.h"
#include "cac/render/trajectory_csv.h"
#include "cac/sim/cartpole_types.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/policy_rollout.h"
#include "cac/tasks/presets/policy_task.h"

namespace cac::app {

namespace {

struct RenderArgs {
  std::string policy;
  std::string trajectory;
  std::string out;
  std::string seconds = "10";
  std::string fps = "50";
  std::string width = "640";
  std::string height = "480";
  std::string seed = "1";
  std::string video;
  std::string config;
  std::string task;  // empty: the config's task_preset, else paper2014
  std::string msaa = "4";
  std::string camera;  // empty: fixed on an absolute track (swing-up), else follow
  std::string caption;
  bool no_overlay = false;
  bool msaa_edges = false;
  bool no_frames = false;
  bool quiet = false;
  bool overwrite = false;
  std::string progress_interval;  // empty: the default
};

// What a render writes into --out: an earlier render's are refused (or removed with
// --overwrite), once every input has been read.
const std::vector<std::string> kRenderFiles{"episode.csv", "frame_*"};

// Flag values checked and converted, each error naming its flag.
struct RenderPlan {
  render::EpisodeOptions episode;
  std::uint64_t seed = 1;
  bool quiet = false;
  double progress_interval_s = kDefaultProgressIntervalS;
};

// Frames one render writes at most (a bit over 5 hours at 50 fps): beyond it a render would run
// for days.
constexpr long long kMaxFrames = 1'000'000;

int parse_positive_int(const char* flag, const std::string& text) {
  const long long v = parse_int(flag, text);
  constexpr long long kMaxPixels = render::kMaxImageSide;  // the renderer's own limit
  if (v <= 0 || v > kMaxPixels) {
    throw UsageError(std::string(flag) + ": " + text + " must be in 1.." +
                     std::to_string(kMaxPixels));
  }
  return static_cast<int>(v);
}

RenderPlan make_plan(const RenderArgs& a) {
  RenderPlan p;
  render::EpisodeOptions& e = p.episode;
  e.render.width = parse_positive_int("--width", a.width);
  e.render.height = parse_positive_int("--height", a.height);
  e.fps = parse_double("--fps", a.fps);
  if (e.fps <= 0.0) throw UsageError("--fps: " + excerpt(a.fps) + " must be > 0");
  e.seconds = parse_double("--seconds", a.seconds);
  if (e.seconds <= 0.0) throw UsageError("--seconds: " + excerpt(a.seconds) + " must be > 0");
  if (e.seconds * e.fps > static_cast<double>(kMaxFrames)) {
    throw UsageError("--seconds: " + excerpt(a.seconds) + " s at --fps " + excerpt(a.fps) +
                     " exceeds the limit of " + std::to_string(kMaxFrames) + " frames");
  }
  const long long msaa = parse_int("--msaa", a.msaa);
  if (msaa < 0 || msaa > 16) throw UsageError("--msaa: " + a.msaa + " must be in 0..16");
  e.render.msaa = static_cast<int>(msaa);
  e.render.msaa_edges_only = a.msaa_edges;
  e.render.overlay = !a.no_overlay;
  if (a.camera.empty() || a.camera == "follow") {
    e.camera = render::CameraMode::Follow;
  } else if (a.camera == "fixed") {
    e.camera = render::CameraMode::Fixed;
  } else {
    throw UsageError("--camera: '" + excerpt(a.camera) + "' is not follow or fixed");
  }
  if (!a.video.empty()) {
    if (e.render.width % 2 != 0) {
      throw UsageError("--width: " + a.width + " must be even with --video (yuv420p)");
    }
    if (e.render.height % 2 != 0) {
      throw UsageError("--height: " + a.height + " must be even with --video (yuv420p)");
    }
    e.video = a.video;
  } else if (a.no_frames) {
    throw UsageError("--no-frames: needs --video FILE.mp4 (otherwise nothing would be written)");
  }
  e.write_frames = !a.no_frames;
  e.out_dir = out_dir("--out", a.out);
  e.caption = a.caption;
  p.seed = parse_seed("--seed", a.seed);
  p.quiet = a.quiet;
  p.progress_interval_s = progress_interval(a.progress_interval);
  return p;
}

// Renders a trajectory sampled at any dt: the single entry point for both input paths.
void render_samples(const std::vector<render::FrameInfo>& samples,
                    const sim::CartPoleParams& params, const RenderPlan& plan) {
  Progress progress({plan.quiet, plan.progress_interval_s, "cac render", "frames"});
  const auto on_frame = [&](int done, int total) {
    throw_if_interrupted();  // the frames written so far are whole; the video is dropped
    progress.update(
        done, total,
        [&] {
          // After the last frame the PNG writer and ffmpeg catch up without further updates.
          const bool encoding_next = done == total && plan.episode.video.has_value();
          return "render: frame " + std::to_string(done) + "/" + std::to_string(total) +
                 (encoding_next ? ", encoding video" : "");
        },
        0, done == total);
  };
  const render::EpisodeResult r = render::render_episode(samples, params, plan.episode, on_frame);
  progress.finish();
  if (!plan.quiet) {
    std::cout << (plan.episode.write_frames ? "wrote " : "rendered ") << r.frames
              << (plan.episode.write_frames ? " frames and" : " frames, wrote")
              << " episode.csv to " << terminal_text(plan.episode.out_dir.string()) << " ("
              << (r.render_s > 0.0 ? r.frames / r.render_s : 0.0) << " frames/s)";
    if (plan.episode.video) {
      // Encoded alongside the rendering: only the tail after the last frame is extra time.
      std::cout << ", video " << terminal_text(plan.episode.video->string()) << " done "
                << r.encode_s << " s after the last frame";
    }
    std::cout << "\n";
  }
}

// On an absolute track (bsa1983, swing-up) the marks are at +-fail_x around x = 0. With a free
// joint (swing-up), unless --camera says otherwise, the camera stays on x = 0 with a view wide
// enough for the cart and the pole at either end of the track, so a swing-up is seen whole.
void show_whole_track(const RenderArgs& a, const tasks::CartPoleTaskParams& t,
                      render::EpisodeOptions& e) {
  constexpr double kMarginM = 0.3;  // [m] beyond the pole's tip at a track end
  e.track_origin = 0.0;
  e.track_limit = t.fail_x;
  if (!a.camera.empty() || !t.free_joint) return;
  e.camera = render::CameraMode::Fixed;
  const double reach = t.fail_x + 2.0 * t.physics.pole_half_length + kMarginM;
  e.render.view_width_m = std::max(e.render.view_width_m, 2.0 * reach);
}

// The samples a renderer takes from a roll-out.
std::vector<render::FrameInfo> frames_of(const std::vector<tasks::RolloutSample>& samples) {
  std::vector<render::FrameInfo> frames;
  frames.reserve(samples.size());
  for (const tasks::RolloutSample& s : samples) {
    render::FrameInfo f;
    f.t = s.t;
    f.state = s.state;
    f.value = s.value;
    f.action = s.action;
    frames.push_back(f);
  }
  return frames;
}

// --video by the output rule (base/output.h), once every input has been read: never one of them,
// nor a file this render writes into --out; an existing file only with --overwrite. A killed
// render's temporary video beside it is removed.
void check_video(const RenderArgs& a, const RenderPlan& plan) {
  if (!plan.episode.video) return;
  const std::filesystem::path& video = *plan.episode.video;
  const OutputTarget target = output_target("--video", video, a.overwrite);
  std::error_code ec;
  const std::filesystem::path parent =
      target.path.has_parent_path() ? target.path.parent_path() : std::filesystem::path(".");
  const std::string name = target.path.filename().string();
  const bool in_out = std::filesystem::weakly_canonical(parent, ec) ==
                      std::filesystem::weakly_canonical(plan.episode.out_dir, ec);
  if (in_out && (name == "episode.csv" || name.rfind("frame_", 0) == 0)) {
    throw UsageError("--video " + excerpt_path(video.string()) +
                     ": names a file this render writes into --out; name another file");
  }
  remove_dead_output_temps(target, video);
}

void run(const RenderArgs& a) {
  RenderPlan plan = make_plan(a);
  plan.episode.video_options.overwrite = a.overwrite;
  if (a.policy.empty() == a.trajectory.empty()) {
    throw UsageError("render: give exactly one of --policy FILE or --trajectory FILE.csv");
  }
  if (!a.policy.empty()) {
    LoadedPolicy loaded = load_policy({a.policy, a.config, a.task});
    const std::unique_ptr<core::Agent>& agent = loaded.agent;
    const tasks::PolicyTask& pt = loaded.task;
    // The roll-out keeps every step's sample: bounded like the frames.
    if (plan.episode.seconds / pt.dt > static_cast<double>(tasks::kMaxRolloutSteps)) {
      throw UsageError("--seconds: " + format_double(plan.episode.seconds) +
                       " s at the policy's dt " + format_double(pt.dt) +
                       " s exceeds the limit of " + std::to_string(tasks::kMaxRolloutSteps) +
                       " roll-out steps");
    }
    const std::vector<render::FrameInfo> samples =
        frames_of(tasks::roll_out_policy(*agent, pt.task, pt.dt, plan.episode.seconds, plan.seed));
    RenderPlan policy_plan = plan;
    // The task actuates the cart's acceleration, or a force on it.
    const bool force = pt.task.actuation == sim::Actuation::Force;
    policy_plan.episode.action_label = force ? "F" : "A";
    policy_plan.episode.action_unit = force ? "N" : "M/S^2";
    policy_plan.episode.action_max = tasks::action_max(pt.task);
    if (pt.task.track == tasks::Track::Absolute) show_whole_track(a, pt.task, policy_plan.episode);
    check_video(a, plan);
    const OutDir claim(plan.episode.out_dir, "render", kRenderFiles, a.overwrite);
    render_samples(samples, pt.task.physics, policy_plan);
    return;
  }
  const std::vector<render::FrameInfo> samples = render::read_trajectory_csv(a.trajectory);
  check_video(a, plan);
  const OutDir claim(plan.episode.out_dir, "render", kRenderFiles, a.overwrite);
  render_samples(samples, sim::CartPoleParams{}, plan);
}

void setup_render(CLI::App& app) {
  auto* cmd = app.add_subcommand("render",
                                 "Render a cart-pole episode to PNG frames, "
                                 "episode.csv and optionally an H.264 MP4 (OSMesa).");
  auto args = std::make_shared<RenderArgs>();
  auto* policy =
      cmd->add_option("--policy", args->policy, "Trained agent (policy.json) to roll out")
          ->type_name("FILE");
  auto* traj = cmd->add_option("--trajectory", args->trajectory,
                               "CSV with t,x,x_dot,theta,theta_dot[,value][,action] to render "
                               "(e.g. from cac replay)")
                   ->type_name("FILE");
  policy->excludes(traj);
  traj->excludes(policy);
  cmd->add_option("--out", args->out, "Output directory (created if missing)")
      ->type_name("DIR")
      ->required();
  cmd->add_option("--seconds", args->seconds, "Episode length to render [s]")
      ->type_name("SECONDS")
      ->capture_default_str();
  cmd->add_option("--fps", args->fps, "Frames per second")->type_name("FPS")->capture_default_str();
  cmd->add_option("--width", args->width, "Image width [px]")
      ->type_name("PX")
      ->capture_default_str();
  cmd->add_option("--height", args->height, "Image height [px]")
      ->type_name("PX")
      ->capture_default_str();
  cmd->add_option("--config", args->config,
                  "Training config.json whose \"task\" the policy is rolled out on "
                  "(default: config.json beside the policy)");
  describe_on_help(cmd->add_option("--task", args->task), "Task of the roll-out", [] {
    return "Task of the roll-out: " + task_choices() +
           " (default: the config's task_preset, else " + std::string(tasks::kDefaultTask) + ")";
  });
  cmd->add_option("--seed", args->seed, "Seed of the policy roll-out")
      ->type_name("INT")
      ->capture_default_str();
  cmd->add_option("--video", args->video,
                  "Also encode FILE.mp4 while rendering (needs ffmpeg, even size)")
      ->type_name("FILE.mp4");
  cmd->add_option("--msaa", args->msaa, "Multisample anti-aliasing samples (0 = off)")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_flag("--msaa-edges", args->msaa_edges,
                "Multisample only the boxes around edges (same image; on llvmpipe no quicker)");
  cmd->add_option("--camera", args->camera,
                  "follow (eases after the cart) or fixed (on the track origin); default: fixed "
                  "on the whole track for the swing-up, else follow")
      ->type_name("MODE");
  cmd->add_option("--caption", args->caption, "Label drawn top-right (A-Z, 0-9, +-.:=/()%)")
      ->type_name("TEXT");
  cmd->add_flag("--no-overlay", args->no_overlay, "Draw the scene only, without text and plots");
  cmd->add_flag("--no-frames", args->no_frames,
                "With --video: write only the MP4 (and episode.csv), no PNG frames");
  cmd->add_flag("--quiet", args->quiet, "No progress line or summary");
  cmd->add_flag("--overwrite", args->overwrite,
                "Replace an earlier render's episode.csv and frames in --out, and an existing "
                "--video file (refused otherwise)");
  add_progress_interval_option(cmd, args->progress_interval);
  cmd->callback([args] { run(*args); });
}

}  // namespace

CAC_REGISTER_COMMAND("render", 70, setup_render)

}  // namespace cac::app
