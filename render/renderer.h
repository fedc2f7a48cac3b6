// The cart-pole renderer: an OSMesa off-screen GL 3.3 core context drawing the track, cart,
// pole and an overlay into an RGB Image. Public header: no GL types (pimpl).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cac/render/frame_info.h"
#include "cac/render/image.h"
#include "cac/sim/cartpole_types.h"

namespace cac::render {

// Pixels of an image side at most: well beyond any video, and a guard against an absurd
// allocation (16384 x 16384 RGB is 768 MiB).
inline constexpr int kMaxImageSide = 16384;

struct RenderOptions {
  int width = 640;   // [px]
  int height = 480;  // [px]
  // MSAA samples; 0 or 1 draws straight into the OSMesa buffer. 4 smooths the thin pole's
  // edges at about a third of the render-only frame rate (see docs/rendering.md).
  int msaa = 4;
  // With msaa > 1: multisample only the screen boxes that hold geometric edges (cart, wheels,
  // pole, rail, marks, their shadows, the horizon), after drawing the frame once per pixel. The
  // same image as the whole frame multisampled (PSNR >= 80 dB), but on llvmpipe no quicker:
  // each box's pass costs about 1 ms whatever its size (docs/rendering.md). Off by default.
  bool msaa_edges_only = false;
  bool overlay = true;  // time, theta, V text, V trace and action bar
  bool shadows = true;  // planar ground shadows (off only to measure their cost: no CLI flag)
  // Track length [m] visible across the image at the rail's depth. 6.0 m shows both failure
  // marks (+-2.4 m) with a margin when the camera sits on the track origin.
  double view_width_m = 6.0;

  // Throws UsageError naming the first invalid field (a side outside 1..kMaxImageSide).
  void validate() const;
};

// Everything about a frame that is not the cart-pole's own state: where the track is, where
// the camera looks, and the recent history the overlay plots. Kept outside Renderer so a
// render is a pure function of (FrameInfo, SceneContext): the same input gives the same bytes.
struct SceneContext {
  double track_origin = 0.0;  // [m] the cart's start x; failure marks at origin +- track_limit
  double track_limit = 2.4;   // [m] failure distance from the start (Barto et al. 1983)
  double camera_x = 0.0;      // [m] world x shown at the image's horizontal centre
  // Recent values of FrameInfo::value, oldest first, ending with the current frame's; plotted
  // as a small trace. Empty: no trace.
  std::vector<double> value_trace;
  double value_min = -1.0;  // plot range of the trace and of the V bar
  double value_max = 1.0;
  // |action| that fills the action bar, in action_unit: the task's f_max [N] or a_max [m/s^2].
  double action_max = 10.0;
  std::string caption;             // optional top-right label, e.g. "CAC DT 0.01"
  std::string action_label = "F";  // "F" force or "A" cart acceleration
  std::string action_unit = "N";   // printed after the action: "N" or "M/S^2" (the font's case)
};

class Renderer {
 public:
  // Creates the GL context, shaders and meshes. Throws UsageError for bad options or params,
  // RuntimeFailure if OSMesa or GL fails (with the reason).
  Renderer(const RenderOptions& options, const sim::CartPoleParams& params);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Draws one frame; the Image has exactly options.width x options.height RGB pixels.
  Image render(const FrameInfo& frame, const SceneContext& scene);
  // Same, into `out` (reused between frames to avoid an allocation per frame).
  void render_into(const FrameInfo& frame, const SceneContext& scene, Image& out);

  const RenderOptions& options() const;
  // GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cac::render
