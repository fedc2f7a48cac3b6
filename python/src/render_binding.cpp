// cac._cac.Frames: rgb_array frames of a CartPoleCore's state through render/'s OSMesa renderer.
// The process has one renderer (one OSMesa context, the safe choice with Mesa), made on the
// first frame, rebuilt only when a frame needs other options, and freed at interpreter exit.
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cac/base/error.h"
#include "env_core.h"
#include "numpy_io.h"

#if CAC_WITH_RENDER
#include "cac/render/camera.h"
#include "cac/render/frame_info.h"
#include "cac/render/image.h"
#include "cac/render/renderer.h"
#endif

namespace cac::python {

namespace py = pybind11;

#if CAC_WITH_RENDER
namespace {

// What the renderer is built from: image options and the pole's geometry.
auto renderer_key(const render::RenderOptions& o, const sim::CartPoleParams& p) {
  return std::make_tuple(o.width, o.height, o.msaa, o.msaa_edges_only, o.overlay, o.shadows,
                         o.view_width_m, p.cart_mass, p.pole_mass, p.pole_half_length, p.gravity);
}
using RendererKey = decltype(renderer_key(render::RenderOptions{}, sim::CartPoleParams{}));

struct SharedRenderer {
  std::unique_ptr<render::Renderer> renderer;
  RendererKey key;
};

SharedRenderer& shared() {
  static SharedRenderer s;
  return s;
}

render::Renderer& renderer_for(const render::RenderOptions& o, const sim::CartPoleParams& p) {
  SharedRenderer& s = shared();
  const RendererKey key = renderer_key(o, p);
  if (!s.renderer || s.key != key) {
    s.renderer.reset();  // the old context goes before the new one is made
    s.renderer = std::make_unique<render::Renderer>(o, p);
    s.key = key;
  }
  return *s.renderer;
}

// One environment's view: its camera follows the cart as `cac render --camera follow` does.
class Frames {
 public:
  // Sizes as Python integers, checked whole: render/'s limits, not a C++ int's wrap or a
  // TypeError for one too large to convert.
  Frames(const py::object& width, const py::object& height, const py::object& msaa, bool overlay,
         const std::string& camera) {
    constexpr long long kIntMin = std::numeric_limits<int>::min();
    constexpr long long kIntMax = std::numeric_limits<int>::max();
    options_.width = static_cast<int>(read_int(width, "render width", kIntMin, kIntMax));
    options_.height = static_cast<int>(read_int(height, "render height", kIntMin, kIntMax));
    options_.msaa = static_cast<int>(read_int(msaa, "render msaa", kIntMin, kIntMax));
    options_.overlay = overlay;
    options_.validate();
    if (camera != "follow" && camera != "fixed") {
      throw UsageError("camera: '" + camera + "' is not follow or fixed");
    }
    follow_ = camera == "follow";
  }

  py::array_t<std::uint8_t> frame(const EnvCore& env) {
    const tasks::CartPoleTask& task = env.task();
    const sim::CartPoleState s = task.state();
    if (env.episode() != episode_ || !camera_) {  // a new episode: the camera starts on the cart
      episode_ = env.episode();
      camera_.emplace(task.start_state().x);
      last_steps_ = 0;
    }
    const double since = static_cast<double>(task.steps() - last_steps_) * task.dt();
    const double camera_x = follow_ ? camera_->update(s.x, since) : task.start_state().x;
    last_steps_ = task.steps();

    render::FrameInfo f;
    f.t = static_cast<double>(task.steps()) * task.dt();
    f.state = s;
    f.action = env.last_input();
    render::SceneContext scene;
    scene.track_origin = task.track_origin();
    scene.track_limit = task.params().fail_x;
    scene.camera_x = camera_x;
    scene.action_max = action_max(task.params());
    const bool force = task.params().actuation == sim::Actuation::Force;
    scene.action_label = force ? "F" : "A";
    scene.action_unit = force ? "N" : "M/S^2";
    renderer_for(options_, task.params().physics).render_into(f, scene, image_);
    py::array_t<std::uint8_t> out({image_.height, image_.width, render::Image::kChannels});
    std::memcpy(out.mutable_data(), image_.rgb.data(), image_.rgb.size());
    return out;
  }

 private:
  render::RenderOptions options_;
  bool follow_ = true;
  std::optional<render::CameraFollow> camera_;
  int episode_ = -1;
  long long last_steps_ = 0;
  render::Image image_;
};

}  // namespace

void bind_render(py::module_& m) {
  m.attr("has_render") = true;
  py::class_<Frames>(m, "Frames", "rgb_array frames of a CartPoleCore (OSMesa)")
      .def(py::init<const py::object&, const py::object&, const py::object&, bool,
                    const std::string&>(),
           py::arg("width") = 640, py::arg("height") = 480, py::arg("msaa") = 4,
           py::arg("overlay") = false, py::arg("camera") = "follow")
      .def("frame", &Frames::frame, py::arg("env"));
  // Before the interpreter tears down, not in a static destructor after it (Mesa's own
  // process-wide state may be gone by then).
  py::module_::import("atexit").attr("register")(
      py::cpp_function([]() { shared().renderer.reset(); }));
}
#else
void bind_render(py::module_& m) { m.attr("has_render") = false; }
#endif

}  // namespace cac::python
