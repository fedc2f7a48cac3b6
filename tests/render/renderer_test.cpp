// Pixel checks on rendered frames: size, lean direction of the pole, the cart's position,
// overlay and shadow presence and bytewise determinism. Objects are found by their distinct hues.
#include "cac/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include <cmath>
#include <optional>

#include "cac/base/error.h"

namespace cac::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

struct Centroid {
  double x = 0.0, y = 0.0;
  int count = 0;
};

// Orange pole: red high, green about 0.6 of red, little blue.
bool is_pole(const std::uint8_t* p) {
  return p[0] > 120 && p[1] > 0.4 * p[0] && p[1] < 0.85 * p[0] && p[2] < 0.35 * p[0];
}
// Red failure marks: red with little green or blue.
bool is_mark(const std::uint8_t* p) { return p[0] > 120 && p[1] < 0.3 * p[0] && p[2] < 0.3 * p[0]; }
// Blue cart: much bluer than the sky (whose green is about 0.7 of its blue).
bool is_cart(const std::uint8_t* p) { return p[2] > 80 && p[2] > 3 * p[0] && p[2] > 1.7 * p[1]; }

template <typename Pred>
Centroid centroid(const Image& img, Pred pred, int y_max = kHeight) {
  Centroid c;
  for (int y = 0; y < std::min(y_max, img.height); ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (pred(img.pixel(x, y))) {
        c.x += x;
        c.y += y;
        ++c.count;
      }
    }
  }
  if (c.count > 0) {
    c.x /= c.count;
    c.y /= c.count;
  }
  return c;
}

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.msaa = 0;
    o.overlay = false;
    renderer_ = new Renderer(o, sim::CartPoleParams{});
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  static Image draw(double x, double theta, double camera_x = 0.0) {
    FrameInfo f;
    f.state.x = x;
    f.state.theta = theta;
    SceneContext s;
    s.camera_x = camera_x;
    return renderer_->render(f, s);
  }
  static Renderer* renderer_;
};

Renderer* RendererTest::renderer_ = nullptr;

TEST_F(RendererTest, ImageHasRequestedSizeAndFormat) {
  const Image img = draw(0.0, 0.0);
  EXPECT_EQ(img.width, kWidth);
  EXPECT_EQ(img.height, kHeight);
  EXPECT_EQ(img.rgb.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
  EXPECT_FALSE(renderer_->gl_renderer().empty());
}

TEST_F(RendererTest, SceneIsNotBlank) {
  const Image img = draw(0.0, 0.0);
  EXPECT_GT(centroid(img, is_pole).count, 50);
  EXPECT_GT(centroid(img, is_cart).count, 100);
}

TEST_F(RendererTest, UprightPoleIsAboveCartCentre) {
  const Image img = draw(0.0, 0.0);
  const Centroid pole = centroid(img, is_pole);
  const Centroid cart = centroid(img, is_cart);
  EXPECT_NEAR(pole.x, cart.x, 2.0);
  EXPECT_LT(pole.y, cart.y);  // image y grows downwards
}

TEST_F(RendererTest, PositiveThetaLeansRightInTheImage) {
  // The pole's centroid sits half a pole length along it: 0.5 m * sin(theta) * 50 px/m
  // to the side of the pivot. Require most of that, with the right sign.
  const double px_per_metre = kWidth / RenderOptions{}.view_width_m;
  for (const double theta : {0.2, 0.6, -0.2, -0.6}) {
    const Image img = draw(0.0, theta);
    const Centroid cart = centroid(img, is_cart);
    const Centroid pole = centroid(img, is_pole, static_cast<int>(cart.y));  // above the cart
    ASSERT_GT(pole.count, 20);
    const double expected = 0.5 * std::sin(theta) * px_per_metre;
    const double offset = pole.x - cart.x;
    EXPECT_GT(offset / expected, 0.7) << "theta " << theta << " offset " << offset << " px";
    EXPECT_LT(offset / expected, 1.3) << "theta " << theta << " offset " << offset << " px";
  }
}

TEST_F(RendererTest, CartFollowsXWithFixedCamera) {
  const double c0 = centroid(draw(0.0, 0.0), is_cart).x;
  const double c_right = centroid(draw(1.0, 0.0), is_cart).x;
  const double c_left = centroid(draw(-1.5, 0.0), is_cart).x;
  EXPECT_NEAR(c0, kWidth / 2.0, 3.0);
  // view_width_m spans the image at the rail's depth (53 px/m at 6 m and 320 px).
  const double px_per_m = kWidth / RenderOptions{}.view_width_m;
  EXPECT_NEAR(c_right - c0, 1.0 * px_per_m, 0.12 * px_per_m);
  EXPECT_NEAR(c0 - c_left, 1.5 * px_per_m, 0.12 * 1.5 * px_per_m);
}

TEST_F(RendererTest, FailureMarksSitAtTheLimitsAroundTheTrackOrigin) {
  // Origin 1 m, camera on it: the marks at 1 +- 2.4 m appear symmetric about the centre, at
  // 2.4 m worth of pixels on either side.
  FrameInfo f;
  f.state.x = 1.0;
  SceneContext s;
  s.track_origin = 1.0;
  s.camera_x = 1.0;
  const Image img = renderer_->render(f, s);
  const double px_per_m = kWidth / RenderOptions{}.view_width_m;
  const Centroid left = centroid(img, [&](const std::uint8_t* p) {
    return is_mark(p) && (p - img.rgb.data()) / 3 % kWidth < kWidth / 2;
  });
  const Centroid right = centroid(img, [&](const std::uint8_t* p) {
    return is_mark(p) && (p - img.rgb.data()) / 3 % kWidth >= kWidth / 2;
  });
  ASSERT_GT(left.count, 20);
  ASSERT_GT(right.count, 20);
  EXPECT_NEAR((left.x + right.x) / 2.0, kWidth / 2.0, 3.0);
  // The posts stand behind the rail, so perspective brings them slightly towards the centre.
  EXPECT_NEAR(right.x - left.x, 2 * 2.4 * px_per_m, 0.1 * 2 * 2.4 * px_per_m);
}

TEST_F(RendererTest, CameraXShiftsTheView) {
  // The cart at the camera's x is always drawn at the centre.
  EXPECT_NEAR(centroid(draw(2.0, 0.0, 2.0), is_cart).x, kWidth / 2.0, 3.0);
}

TEST_F(RendererTest, SameInputGivesIdenticalBytes) {
  const Image a = draw(0.3, 0.1);
  draw(-1.0, -0.3);  // state in between must not leak into the next frame
  const Image b = draw(0.3, 0.1);
  EXPECT_TRUE(a == b);
}

TEST(RendererOptions, OverlayAndMsaaRender) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.msaa = 4;
  Renderer with(o, sim::CartPoleParams{});
  o.overlay = false;
  Renderer without(o, sim::CartPoleParams{});
  FrameInfo f;
  f.value = 0.5;
  f.action = 5.0;
  SceneContext s;
  s.value_trace = {0.0, 0.2, 0.5};
  const Image a = with.render(f, s);
  const Image b = without.render(f, s);
  ASSERT_EQ(a.width, kWidth);
  // The readout panel sits top-left: those pixels differ, the centre of the scene does not.
  int differ_corner = 0;
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 60; ++x) differ_corner += a.pixel(x, y)[0] != b.pixel(x, y)[0];
  }
  EXPECT_GT(differ_corner, 200);
  EXPECT_EQ(a.pixel(kWidth / 2, kHeight / 2)[0], b.pixel(kWidth / 2, kHeight / 2)[0]);
  EXPECT_TRUE(with.render(f, s) == a);
}

// Multisampling only the boxes around edges gives the whole-frame MSAA image: every pixel
// within one level (rounding inside the ground's shading), while no anti-aliasing differs by far
// more along the edges.
TEST(RendererOptions, MsaaAroundEdgesMatchesWholeFrameMsaa) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.msaa = 4;
  Renderer full(o, sim::CartPoleParams{});
  o.msaa_edges_only = true;
  Renderer edges(o, sim::CartPoleParams{});
  o.msaa = 0;
  Renderer none(o, sim::CartPoleParams{});
  FrameInfo f;
  f.state = {0.4, 0.0, 0.3, 0.0};  // a leaning pole: slanted edges
  f.action = 5.0;
  SceneContext s;
  s.camera_x = 0.2;
  const Image a = full.render(f, s);
  const Image b = edges.render(f, s);
  const Image c = none.render(f, s);
  int worst_edges = 0, worst_none = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    worst_edges = std::max(worst_edges, std::abs(int{a.rgb[i]} - int{b.rgb[i]}));
    worst_none = std::max(worst_none, std::abs(int{a.rgb[i]} - int{c.rgb[i]}));
  }
  EXPECT_LE(worst_edges, 1);
  EXPECT_GT(worst_none, 20);
}

// A shadow only darkens the ground: without shadows no pixel is darker, and some are lighter.
TEST(RendererOptions, ShadowsOnlyDarken) {
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.msaa = 0;
  o.overlay = false;
  Renderer with(o, sim::CartPoleParams{});
  o.shadows = false;
  Renderer without(o, sim::CartPoleParams{});
  const Image a = with.render(FrameInfo{}, SceneContext{});
  const Image b = without.render(FrameInfo{}, SceneContext{});
  int lighter = 0;
  int darker = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    lighter += b.rgb[i] > a.rgb[i];
    darker += b.rgb[i] < a.rgb[i];
  }
  EXPECT_GT(lighter, 0);
  EXPECT_EQ(darker, 0);
}

TEST(RendererOptions, BadOptionsAreUsageErrors) {
  RenderOptions o;
  o.width = 0;
  EXPECT_THROW(Renderer(o, sim::CartPoleParams{}), UsageError);
  o = RenderOptions{};
  o.msaa = 64;
  EXPECT_THROW(Renderer(o, sim::CartPoleParams{}), UsageError);
  sim::CartPoleParams p;
  p.pole_half_length = -1.0;
  EXPECT_THROW(Renderer(RenderOptions{}, p), UsageError);
}

}  // namespace
}  // namespace cac::render
