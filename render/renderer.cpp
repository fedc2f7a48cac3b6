// The cart-pole scene in GL 3.3 core: sky gradient, gridded ground, rail with failure marks,
// cart with wheels, pole, planar shadows, then the overlay; read back as top-down RGB.
#include "cac/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "cac/base/error.h"
#include "cac/base/number.h"
#include "cac/render/edge_boxes.h"
#include "cac/render/gl_context.h"
#include "cac/render/math3d.h"
#include "cac/render/meshes.h"
#include "cac/render/overlay.h"
#include "cac/render/scene_layout.h"
#include "cac/render/shaders.h"

namespace cac::render {

namespace {

using m3d::Mat4;
using m3d::Vec3;

// Camera: a narrow field of view keeps the track's perspective mild, so pixel x is nearly
// proportional to world x. The eye sits a little above the pivot and looks slightly down.
constexpr float kFovYDeg = 28.0F;
constexpr float kEyeHeight = 1.35F;
constexpr float kTargetHeight = 0.7F;
constexpr float kNear = 0.1F;
constexpr float kFar = 100.0F;

// Colours (sRGB) of the sky, the ground and the light (the bodies': scene_layout.h).
constexpr Vec3 kGroundColor{0.62F, 0.66F, 0.58F};
constexpr Rgba kSkyTop{0.42F, 0.6F, 0.84F, 1.0F};
constexpr Rgba kSkyHorizon{0.82F, 0.87F, 0.92F, 1.0F};
constexpr float kSkyGradientFraction = 0.6F;  // of the image height, from the top
constexpr float kShadowAlpha = 0.35F;
const Vec3 kLightDir = m3d::normalize({-0.35F, 1.0F, 0.55F});  // sun up-left, behind camera

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0F;
constexpr int kMaxMsaaSamples = 16;
constexpr int kRgbaBytes = 4;

// Pixels around a body's projected bounding box that are multisampled too: the box's corners are
// rounded outwards already, this keeps the edge pixels' neighbours (where MSAA and one sample
// per pixel agree) inside the box as well, against rounding in the rasteriser.
constexpr int kEdgeMarginPx = 2;

}  // namespace

void RenderOptions::validate() const {
  for (const auto& [name, side] : {std::pair{"width", width}, std::pair{"height", height}}) {
    if (side < 1 || side > kMaxImageSide) {
      throw UsageError(std::string("render ") + name + " " + std::to_string(side) +
                       " must be in 1.." + std::to_string(kMaxImageSide));
    }
  }
  if (msaa < 0 || msaa > kMaxMsaaSamples) {
    throw UsageError("render msaa " + std::to_string(msaa) + " must be in 0.." +
                     std::to_string(kMaxMsaaSamples));
  }
  if (!(view_width_m > 0.0) || !std::isfinite(view_width_m)) {
    throw UsageError("render view_width_m " + format_double(view_width_m) + " must be positive");
  }
}

struct Renderer::Impl {
  RenderOptions options;
  sim::CartPoleParams params;
  gl::Context context;
  gl::Program scene{shaders::kSceneVertex, shaders::kSceneFragment};
  gl::Program flat{shaders::kFlatVertex, shaders::kFlatFragment};
  Mesh cube = upload(cube_vertices());
  Mesh cylinder = upload(cylinder_vertices());
  Mesh ground = upload(ground_vertices(kGroundHalfSize));
  gl::VertexArray flat_vao = gl::make_vertex_array();
  gl::Buffer flat_vbo = gl::make_buffer();
  std::unique_ptr<gl::MultisampleTarget> msaa_target;
  std::vector<float> flat_vertices;  // reused between frames

  // Uniform locations, looked up once.
  GLint u_model, u_view_proj, u_color, u_specular, u_mode, u_light_dir, u_eye, u_fog_color,
      u_shadow_alpha, u_flat_proj;

  // The body runs before the members' destructors: make this context current so the GL
  // objects are deleted in it, not in whichever context another Renderer left current.
  ~Impl() {
    try {
      context.make_current();
    } catch (const RuntimeFailure&) {  // nothing sensible to do in a destructor
    }
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  Impl(const RenderOptions& o, const sim::CartPoleParams& p)
      : options(o), params(p), context(o.width, o.height) {
    u_model = scene.uniform("u_model");
    u_view_proj = scene.uniform("u_view_proj");
    u_color = scene.uniform("u_color");
    u_specular = scene.uniform("u_specular");
    u_mode = scene.uniform("u_mode");
    u_light_dir = scene.uniform("u_light_dir");
    u_eye = scene.uniform("u_eye");
    u_fog_color = scene.uniform("u_fog_color");
    u_shadow_alpha = scene.uniform("u_shadow_alpha");
    u_flat_proj = flat.uniform("u_proj");
    if (o.msaa > 1) {
      msaa_target = std::make_unique<gl::MultisampleTarget>(o.width, o.height, o.msaa);
    }
    glBindVertexArray(flat_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, flat_vbo.get());
    constexpr GLsizei kStride = 6 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, kStride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kStride,
                          // GL takes a buffer offset as a pointer.
                          reinterpret_cast<const void*>(2 * sizeof(float)));  // NOLINT
    glBindVertexArray(0);
  }

  void push_rect(float x0, float y0, float x1, float y1, Rgba top, Rgba bottom) {
    const float quad[6][6] = {{x0, y0, top.r, top.g, top.b, top.a},
                              {x1, y0, top.r, top.g, top.b, top.a},
                              {x1, y1, bottom.r, bottom.g, bottom.b, bottom.a},
                              {x0, y0, top.r, top.g, top.b, top.a},
                              {x1, y1, bottom.r, bottom.g, bottom.b, bottom.a},
                              {x0, y1, bottom.r, bottom.g, bottom.b, bottom.a}};
    for (const auto& v : quad) flat_vertices.insert(flat_vertices.end(), v, v + 6);
  }

  void draw_flat() {
    if (flat_vertices.empty()) return;
    glUseProgram(flat.get());
    const Mat4 proj = m3d::orthographic(0.0F, static_cast<float>(options.width),
                                        static_cast<float>(options.height), 0.0F);
    glUniformMatrix4fv(u_flat_proj, 1, GL_FALSE, proj.m.data());
    glBindVertexArray(flat_vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, flat_vbo.get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(flat_vertices.size() * sizeof(float)),
                 flat_vertices.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(flat_vertices.size() / 6));
    glBindVertexArray(0);
    flat_vertices.clear();
  }

  void draw_mesh(const Mesh& mesh, const Mat4& model, Vec3 color, float specular, int mode) {
    glUniformMatrix4fv(u_model, 1, GL_FALSE, model.m.data());
    glUniform3f(u_color, color.x, color.y, color.z);
    glUniform1f(u_specular, specular);
    glUniform1i(u_mode, mode);
    glBindVertexArray(mesh.vao.get());
    glDrawArrays(GL_TRIANGLES, 0, mesh.count);
  }

  // Sky, ground, shadows and bodies into the bound framebuffer (cleared first; a scissor box
  // limits both the clear and the drawing).
  void draw_world(const Mat4& view_proj, Vec3 eye, const std::vector<Draw>& draws) {
    const int w = options.width, h = options.height;
    glViewport(0, 0, w, h);
    glClearColor(kSkyHorizon.r, kSkyHorizon.g, kSkyHorizon.b, 1.0F);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    // Sky: a vertical gradient behind everything.
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    push_rect(0, 0, static_cast<float>(w), static_cast<float>(h) * kSkyGradientFraction, kSkyTop,
              kSkyHorizon);
    draw_flat();

    glUseProgram(scene.get());
    glUniformMatrix4fv(u_view_proj, 1, GL_FALSE, view_proj.m.data());
    glUniform3f(u_light_dir, kLightDir.x, kLightDir.y, kLightDir.z);
    glUniform3f(u_eye, eye.x, eye.y, eye.z);
    glUniform3f(u_fog_color, kSkyHorizon.r, kSkyHorizon.g, kSkyHorizon.b);
    glUniform1f(u_shadow_alpha, kShadowAlpha);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    draw_mesh(ground, Mat4::identity(), kGroundColor, 0.0F, shaders::kModeGround);

    // Shadows before the objects: each ground pixel is darkened once (stencil), whatever
    // how many shadow triangles overlap it.
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glDepthMask(GL_FALSE);
    const Mat4 flatten = m3d::planar_shadow(kLightDir, kShadowLift);
    for (const Draw& dr : draws) {
      if (dr.casts_shadow && options.shadows) {
        draw_mesh(*dr.mesh, flatten * dr.model, {}, 0.0F, shaders::kModeShadow);
      }
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    for (const Draw& dr : draws) {
      draw_mesh(*dr.mesh, dr.model, dr.color, dr.specular, shaders::kModeLit);
    }
  }

  // The screen boxes holding every edge: of the bodies, of their shadows and of the ground's far
  // side (the ground's own triangles meet inside it, under one colour).
  std::vector<PixelBox> edge_boxes(const Mat4& view, const Mat4& view_proj,
                                   const std::vector<Draw>& draws) const {
    const Mat4 flatten = m3d::planar_shadow(kLightDir, kShadowLift);
    std::vector<PixelBox> boxes;
    for (const Draw& dr : draws) {
      boxes.push_back(screen_box(view_proj * dr.model, dr.mesh->lo, dr.mesh->hi, options.width,
                                 options.height, kEdgeMarginPx));
      if (dr.casts_shadow && options.shadows) {
        boxes.push_back(screen_box(view_proj * flatten * dr.model, dr.mesh->lo, dr.mesh->hi,
                                   options.width, options.height, kEdgeMarginPx));
      }
    }
    // The ground's far side against the sky: a thin band across the image where the far clip
    // plane cuts the ground (the camera has no roll, so eye depth does not depend on x and the
    // cut is the line z = z_far), and one at the ground's far edge, if nearer.
    const float z_far = (-kFar - view.at(2, 3)) / view.at(2, 2);
    for (const float z : {z_far, -kGroundHalfSize}) {
      boxes.push_back(screen_box(view_proj, {-kGroundHalfSize, 0, z}, {kGroundHalfSize, 0, z},
                                 options.width, options.height, kEdgeMarginPx));
    }
    return merge_boxes(std::move(boxes));
  }

  void render_into(const FrameInfo& frame, const SceneContext& scene_ctx, Image& out) {
    context.make_current();
    const int w = options.width, h = options.height;

    // Camera: distance chosen so view_width_m of track spans the image at the rail's depth.
    const float aspect = static_cast<float>(w) / static_cast<float>(h);
    const float fovy = kFovYDeg * kDegToRad;
    const float distance =
        static_cast<float>(options.view_width_m) / 2.0F / (std::tan(fovy / 2) * aspect);
    const auto cam_x = static_cast<float>(scene_ctx.camera_x);
    const Vec3 eye{cam_x, kEyeHeight, distance};
    const Mat4 view = m3d::look_at(eye, {cam_x, kTargetHeight, 0}, {0, 1, 0});
    const Mat4 view_proj = m3d::perspective(fovy, aspect, kNear, kFar) * view;
    const std::vector<Draw> draws =
        layout_scene(frame, scene_ctx, params.pole_half_length, cube, cylinder);

    const bool edges_only = msaa_target && options.msaa_edges_only;
    if (msaa_target && !edges_only) {
      msaa_target->bind();
    } else {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    draw_world(view_proj, eye, draws);
    if (edges_only) {
      // The same world again, multisampled, in the boxes around the edges only; each box's
      // samples then replace its single-sample pixels.
      const std::vector<PixelBox> boxes = edge_boxes(view, view_proj, draws);
      glEnable(GL_SCISSOR_TEST);
      for (const PixelBox& b : boxes) {
        // llvmpipe leaves some samples of a multisampled scissor box's border pixels undrawn:
        // draw one pixel beyond the box and resolve the box alone, before the next box's ring
        // of such pixels can land in it.
        const int x0 = std::max(b.x0 - 1, 0), y0 = std::max(b.y0 - 1, 0);
        const int x1 = std::min(b.x1 + 1, w), y1 = std::min(b.y1 + 1, h);
        msaa_target->bind();
        glScissor(x0, y0, x1 - x0, y1 - y0);
        draw_world(view_proj, eye, draws);
        glDisable(GL_SCISSOR_TEST);  // the blit is scissored too
        msaa_target->resolve(b.x0, b.y0, b.x1, b.y1);
        glEnable(GL_SCISSOR_TEST);
      }
      glDisable(GL_SCISSOR_TEST);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    if (options.overlay) {
      glDisable(GL_DEPTH_TEST);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      for (const ColoredRect& cr : build_overlay(frame, scene_ctx, w, h)) {
        const auto& r = cr.rect;
        push_rect(static_cast<float>(r.x), static_cast<float>(r.y), static_cast<float>(r.x + r.w),
                  static_cast<float>(r.y + r.h), cr.color, cr.color);
      }
      draw_flat();
      glDisable(GL_BLEND);
    }

    if (msaa_target && !edges_only) msaa_target->resolve();
    glFinish();  // the OSMesa buffer now holds the frame

    // OSMesa's buffer is bottom-up RGBA; the Image is top-down RGB.
    if (out.width != w || out.height != h) out = Image(w, h);
    const unsigned char* src = context.buffer().data();
    for (int y = 0; y < h; ++y) {
      const unsigned char* row = src + static_cast<std::size_t>(h - 1 - y) * w * kRgbaBytes;
      std::uint8_t* dst = out.pixel(0, y);
      for (int px = 0; px < w; ++px) {
        dst[0] = row[0];
        dst[1] = row[1];
        dst[2] = row[2];
        dst += Image::kChannels;
        row += kRgbaBytes;
      }
    }
  }
};

Renderer::Renderer(const RenderOptions& options, const sim::CartPoleParams& params) {
  options.validate();
  params.validate();
  impl_ = std::make_unique<Impl>(options, params);
}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Image Renderer::render(const FrameInfo& frame, const SceneContext& scene) {
  Image out;
  impl_->render_into(frame, scene, out);
  return out;
}

void Renderer::render_into(const FrameInfo& frame, const SceneContext& scene, Image& out) {
  impl_->render_into(frame, scene, out);
}

const RenderOptions& Renderer::options() const { return impl_->options; }

std::string Renderer::gl_renderer() const { return impl_->context.renderer_name(); }

}  // namespace cac::render
