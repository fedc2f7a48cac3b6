// Tests of the cart-pole's Gaussian grid (axis order and centres, widths, bad grids) and of the
// upright linear and quadratic features (the gate's closed form, the products, evenness,
// continuity across +-pi, a peak a linear read-out can form, the code's length), the upright
// grid, and the swing's energy code (its closed-form energy, normalization, oddness, gate).
#include "cac/tasks/cartpole/cartpole_rbf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "cac/base/error.h"
#include "cac/core/codes/grid_code.h"

namespace cac::tasks {
namespace {

constexpr double kPi = std::numbers::pi;

// validate_rbf_grid's message for `grid`, or "no error".
std::string message(const RbfGrid& grid) {
  try {
    validate_rbf_grid(grid);
  } catch (const UsageError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(CartPoleRbf, AxesSpanTheTrackTheCircleAndTheVelocityRanges) {
  RbfGrid g;
  g.x = 3;
  g.x_dot = 5;
  g.theta = 12;
  g.theta_dot = 9;
  const core::RbfCode c = cartpole_rbf_code(g, 2.4);
  ASSERT_EQ(c.dims(), 4);
  EXPECT_EQ(c.units(), 3 * 5 * 12 * 9);
  const auto& ax = c.axes();
  EXPECT_EQ(ax[0].name, "x");
  EXPECT_DOUBLE_EQ(ax[0].centers.front(), -2.4);
  EXPECT_DOUBLE_EQ(ax[0].centers.back(), 2.4);
  EXPECT_DOUBLE_EQ(ax[0].width, 2.4);
  EXPECT_DOUBLE_EQ(ax[1].centers.back(), g.x_dot_max);
  EXPECT_EQ(ax[2].name, "theta");
  EXPECT_DOUBLE_EQ(ax[2].centers.front(), 0.0);  // upright is a centre
  EXPECT_DOUBLE_EQ(ax[2].period, 2 * kPi);
  EXPECT_DOUBLE_EQ(ax[2].width, 2 * kPi / 12);
  EXPECT_DOUBLE_EQ(ax[3].centers.front(), -g.theta_dot_max);
  EXPECT_DOUBLE_EQ(ax[3].width, 2 * g.theta_dot_max / 8);
}

TEST(CartPoleRbf, RefusesTooFewCentresAndBadRanges) {
  RbfGrid g;
  g.x = 1;
  EXPECT_THROW(validate_rbf_grid(g), UsageError);
  g = RbfGrid{};
  g.theta = 2;
  EXPECT_THROW(validate_rbf_grid(g), UsageError);
  g = RbfGrid{};
  g.theta_dot_max = 0.0;
  EXPECT_THROW(validate_rbf_grid(g), UsageError);
  EXPECT_NO_THROW(validate_rbf_grid(RbfGrid{}));
}

// g = cos(theta/2)^(2k): 1 upright, 0 hanging, even, 2 pi-periodic, strictly decreasing from
// upright to hanging, and exp(-k theta^2/4) near upright (ln cos u = -u^2/2 - u^4/12 ...).
TEST(CartPoleRbf, UprightGateIsOneUprightZeroHangingAndABumpBetween) {
  for (const double k : {1.0, 4.0, 16.0}) {
    EXPECT_DOUBLE_EQ(upright_gate(0.0, k), 1.0);
    EXPECT_LT(upright_gate(kPi, k), 1e-15);
    EXPECT_LT(upright_gate(-kPi, k), 1e-15);
    EXPECT_DOUBLE_EQ(upright_gate(0.3, k), upright_gate(-0.3, k));
    EXPECT_NEAR(upright_gate(0.3 + 4 * kPi, k), upright_gate(0.3, k), 1e-12);
    double previous = 1.0;
    for (int i = 1; i <= 100; ++i) {
      const double g = upright_gate(i * kPi / 100, k);
      EXPECT_LT(g, previous) << i;
      previous = g;
    }
    const double th = 0.01;
    EXPECT_NEAR(upright_gate(th, k), std::exp(-k * th * th / 4), 1e-8);
  }
  // The swing-up's gate is nearly 1 over the 12 deg hold and gone a quarter turn away.
  const double k = RbfGrid{}.gate_power;
  EXPECT_GT(upright_gate(12.0 * kPi / 180, k), 0.8);
  EXPECT_LT(upright_gate(kPi / 2, k), 1e-4);
}

TEST(CartPoleRbf, UprightFeaturesAreTheGatedScaledStateAndContinuousAcrossPi) {
  RbfGrid g;
  g.upright_linear = true;
  constexpr double kTrack = 2.4;
  std::array<double, kUprightFeatures> out{};
  upright_features(g, kTrack, std::array{0.6, -0.9, 0.1, 1.5}, out);
  const double gate = upright_gate(0.1, g.gate_power);
  EXPECT_DOUBLE_EQ(out[0], gate * 0.1 / g.upright_theta_scale);
  EXPECT_DOUBLE_EQ(out[1], gate * 1.5 / g.upright_theta_dot_scale);
  EXPECT_DOUBLE_EQ(out[2], gate * 0.6 / kTrack);
  EXPECT_DOUBLE_EQ(out[3], gate * -0.9 / g.x_dot_max);
  // The wrapped angle jumps by 2 pi at hanging; the features do not, and vanish there.
  std::array<double, kUprightFeatures> a{};
  std::array<double, kUprightFeatures> b{};
  upright_features(g, kTrack, std::array{0.6, -0.9, kPi - 1e-6, 7.0}, a);
  upright_features(g, kTrack, std::array{0.6, -0.9, -kPi + 1e-6, 7.0}, b);
  for (int k = 0; k < kUprightFeatures; ++k) {
    EXPECT_NEAR(a[k], b[k], 1e-12);
    EXPECT_LT(std::abs(a[k]), 1e-12);
  }
  std::array<double, kUprightFeatures + 1> wrong{};
  EXPECT_THROW(upright_features(g, kTrack, std::array{0.0, 0.0, 0.0, 0.0}, wrong),
               std::invalid_argument);
}

TEST(CartPoleRbf, TheUprightFeaturesAddFourInputsAndNeedPositiveScales) {
  RbfGrid g;
  const int grid_units = g.x * g.x_dot * g.theta * g.theta_dot;
  EXPECT_EQ(rbf_code_dim(g), grid_units);
  g.upright_linear = true;
  EXPECT_EQ(rbf_code_dim(g), grid_units + kUprightFeatures);
  for (double RbfGrid::*field :
       {&RbfGrid::gate_power, &RbfGrid::upright_theta_scale, &RbfGrid::upright_theta_dot_scale}) {
    RbfGrid bad;
    bad.*field = 0.0;
    EXPECT_THROW(validate_rbf_grid(bad), UsageError);
    bad.*field = std::nan("");
    EXPECT_THROW(validate_rbf_grid(bad), UsageError);
  }
}

// The quadratic features are g times (1 and the upper triangle of q q^T), q = the linear
// features / g: so each product is (linear_i linear_j) / g, in the row-major order of i <= j.
TEST(CartPoleRbf, UprightQuadraticFeaturesAreTheGatedProductsOfTheScaledState) {
  RbfGrid g;
  constexpr double kTrack = 2.4;
  const std::array state{0.6, -0.9, 0.1, 1.5};
  std::array<double, kUprightFeatures> lin{};
  std::array<double, kUprightQuadraticFeatures> quad{};
  upright_features(g, kTrack, state, lin);
  upright_quadratic_features(g, kTrack, state, quad);
  const double gate = upright_gate(0.1, g.gate_power);
  EXPECT_DOUBLE_EQ(quad[0], gate);
  EXPECT_NEAR(quad[1], gate * (0.1 / g.upright_theta_scale) * (0.1 / g.upright_theta_scale), 1e-14);
  EXPECT_NEAR(quad[2], gate * (0.1 / g.upright_theta_scale) * (1.5 / g.upright_theta_dot_scale),
              1e-14);
  EXPECT_NEAR(quad[10], gate * (-0.9 / g.x_dot_max) * (-0.9 / g.x_dot_max), 1e-14);
  int n = 1;
  for (int i = 0; i < kUprightFeatures; ++i) {
    for (int j = i; j < kUprightFeatures; ++j, ++n) {
      EXPECT_NEAR(quad[n], lin[i] * lin[j] / gate, 1e-12) << i << " " << j;
    }
  }
  EXPECT_EQ(n, kUprightQuadraticFeatures);
  std::array<double, kUprightQuadraticFeatures + 1> wrong{};
  EXPECT_THROW(upright_quadratic_features(g, kTrack, state, wrong), std::invalid_argument);
}

// Even under s -> -s (the symmetry of a held pole's value with the cart at rest), continuous
// across the wrapped angle's jump at hanging, and vanishing there.
TEST(CartPoleRbf, UprightQuadraticFeaturesAreEvenAndContinuousAcrossPi) {
  RbfGrid g;
  constexpr double kTrack = 2.4;
  std::array<double, kUprightQuadraticFeatures> a{};
  std::array<double, kUprightQuadraticFeatures> b{};
  upright_quadratic_features(g, kTrack, std::array{0.6, -0.9, 0.25, 1.5}, a);
  upright_quadratic_features(g, kTrack, std::array{-0.6, 0.9, -0.25, -1.5}, b);
  for (int k = 0; k < kUprightQuadraticFeatures; ++k) EXPECT_DOUBLE_EQ(a[k], b[k]) << k;
  upright_quadratic_features(g, kTrack, std::array{0.6, -0.9, kPi - 1e-6, 7.0}, a);
  upright_quadratic_features(g, kTrack, std::array{0.6, -0.9, -kPi + 1e-6, 7.0}, b);
  for (int k = 0; k < kUprightQuadraticFeatures; ++k) {
    EXPECT_NEAR(a[k], b[k], 1e-12);
    EXPECT_LT(std::abs(a[k]), 1e-12);
  }
}

// What the linear features cannot do: with weights (1, -Q's upper triangle, off-diagonals
// doubled) a linear read-out is exactly g(theta) (1 - q^T Q q), which for Q positive definite
// peaks at upright at rest: 1 there and below 1 at every other state.
TEST(CartPoleRbf, ALinearReadOutOfTheQuadraticFeaturesCanPeakAtUpright) {
  RbfGrid g;
  constexpr double kTrack = 2.4;
  // Q = diag(1, 0.5, 0.25, 0.25) + 0.2 (e0 e1^T + e1 e0^T): positive definite (0.2^2 < 0.5).
  std::array<std::array<double, kUprightFeatures>, kUprightFeatures> q_mat{};
  const std::array diag{1.0, 0.5, 0.25, 0.25};
  for (int i = 0; i < kUprightFeatures; ++i) q_mat[i][i] = diag[i];
  q_mat[0][1] = q_mat[1][0] = 0.2;
  std::array<double, kUprightQuadraticFeatures> w{};
  w[0] = 1.0;
  int n = 1;
  for (int i = 0; i < kUprightFeatures; ++i) {
    for (int j = i; j < kUprightFeatures; ++j) w[n++] = -(i == j ? 1.0 : 2.0) * q_mat[i][j];
  }
  auto value = [&](const std::array<double, 4>& s) {
    std::array<double, kUprightQuadraticFeatures> f{};
    upright_quadratic_features(g, kTrack, s, f);
    double v = 0.0;
    for (int k = 0; k < kUprightQuadraticFeatures; ++k) v += w[k] * f[k];
    return v;
  };
  EXPECT_DOUBLE_EQ(value({0.0, 0.0, 0.0, 0.0}), 1.0);
  for (const std::array<double, 4> s : {std::array{0.0, 0.0, 0.05, 0.0},
                                        {0.0, 0.0, -0.05, 0.0},
                                        {0.0, 0.0, 0.0, 0.3},
                                        {0.5, -0.4, 0.1, -0.2},
                                        {-1.0, 0.0, -0.2, 0.6},
                                        {0.0, 0.0, 1.0, 0.0}}) {
    const std::array q{s[2] / g.upright_theta_scale, s[3] / g.upright_theta_dot_scale,
                       s[0] / kTrack, s[1] / g.x_dot_max};
    double form = 0.0;
    for (int i = 0; i < kUprightFeatures; ++i) {
      for (int j = 0; j < kUprightFeatures; ++j) form += q[i] * q_mat[i][j] * q[j];
    }
    EXPECT_NEAR(value(s), upright_gate(s[2], g.gate_power) * (1.0 - form), 1e-12);
    EXPECT_LT(value(s), 1.0);
  }
}

TEST(CartPoleRbf, TheUprightQuadraticFeaturesAddElevenInputsAfterTheLinearOnes) {
  RbfGrid g;
  const int grid_units = g.x * g.x_dot * g.theta * g.theta_dot;
  EXPECT_EQ(kUprightQuadraticFeatures, 11);
  g.upright_quadratic = true;
  EXPECT_EQ(rbf_code_dim(g), grid_units + kUprightQuadraticFeatures);
  g.upright_linear = true;
  EXPECT_EQ(rbf_code_dim(g), grid_units + kUprightFeatures + kUprightQuadraticFeatures);
}

// The upright grid is g(theta) times the actor code rbf-odd's grid of the scaled state, bit for
// bit: over (theta/theta_s, theta_dot/theta_dot_s), and with the cart's axes over all four.
TEST(CartPoleRbf, UprightGridIsTheGatedOddGridOfTheScaledState) {
  constexpr double kTrack = 2.4;
  const std::array state{0.6, -0.9, 0.15, -1.1};
  for (const bool cart : {false, true}) {
    RbfGrid g;
    g.upright_grid = 5;
    g.upright_grid_range = 1.5;
    g.upright_grid_cart = cart;
    const UprightGrid grid(g, kTrack);
    core::GridCodeParams p;
    p.centres = 5;
    p.range = 1.5;
    const int axes = cart ? 4 : 2;
    const core::GridCode odd(p, axes, /*odd=*/true);
    ASSERT_EQ(grid.dim(), odd.dim());
    EXPECT_EQ(grid.dim(), cart ? 312 : 12);
    const std::array q{0.15 / g.upright_theta_scale, -1.1 / g.upright_theta_dot_scale, 0.6 / kTrack,
                       -0.9 / g.x_dot_max};
    std::vector<double> want(static_cast<std::size_t>(odd.dim()));
    odd.encode(std::span<const double>(q).first(static_cast<std::size_t>(axes)), want);
    std::vector<double> got(want.size());
    grid.features(state, got);
    const double gate = upright_gate(0.15, g.gate_power);
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k], gate * want[k]) << k;
    std::vector<double> wrong(want.size() + 1);
    EXPECT_THROW(grid.features(state, wrong), std::invalid_argument);
  }
}

// With upright_grid_odd false the code is g(theta) times the whole grid b(q), bit for bit: n^axes
// units that sum to g(theta) (the grid is normalized), and mirror images of each other under
// state -> -state (unit k at centre c takes the value of the unit at -c), so a read-out of it can
// be even in the state and peak at upright, which the odd part cannot.
TEST(CartPoleRbf, TheWholeUprightGridIsTheGatedNormalizedGridAndMirrorsItself) {
  constexpr double kTrack = 2.4;
  const std::array state{0.6, -0.9, 0.15, -1.1};
  const std::array mirrored{-0.6, 0.9, -0.15, 1.1};
  for (const bool cart : {false, true}) {
    RbfGrid g;
    g.upright_grid = 5;
    g.upright_grid_range = 1.5;
    g.upright_grid_cart = cart;
    g.upright_grid_odd = false;
    const UprightGrid grid(g, kTrack);
    core::GridCodeParams p;
    p.centres = 5;
    p.range = 1.5;
    const int axes = cart ? 4 : 2;
    const core::GridCode whole(p, axes, /*odd=*/false);
    ASSERT_EQ(grid.dim(), whole.dim());
    ASSERT_EQ(grid.dim(), cart ? 625 : 25);
    EXPECT_EQ(upright_grid_dim(g), grid.dim());
    const std::array q{0.15 / g.upright_theta_scale, -1.1 / g.upright_theta_dot_scale, 0.6 / kTrack,
                       -0.9 / g.x_dot_max};
    std::vector<double> want(static_cast<std::size_t>(whole.dim()));
    whole.encode(std::span<const double>(q).first(static_cast<std::size_t>(axes)), want);
    std::vector<double> got(want.size());
    grid.features(state, got);
    const double gate = upright_gate(0.15, g.gate_power);
    double sum = 0.0;
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_EQ(got[k], gate * want[k]) << k;
      sum += got[k];
    }
    EXPECT_NEAR(sum, gate, 1e-14);
    std::vector<double> back(want.size());
    grid.features(mirrored, back);
    // Unit k's digits in base 5 (first axis fastest) are its centre indices; the mirror image
    // has every index i replaced by 4 - i, which is unit (n^axes - 1) - k.
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_NEAR(back[got.size() - 1 - k], got[k], 1e-15) << k;
    }
  }
}

// Odd bit for bit under state -> -state (so tanh(w.f) keeps the hand catch's mirror symmetry),
// continuous across the wrapped angle's jump at hanging, and vanishing there.
TEST(CartPoleRbf, UprightGridIsOddAndContinuousAcrossPi) {
  constexpr double kTrack = 2.4;
  RbfGrid g;
  g.upright_grid = 6;
  g.upright_grid_cart = true;
  const UprightGrid grid(g, kTrack);
  std::vector<double> a(static_cast<std::size_t>(grid.dim()));
  std::vector<double> b(a.size());
  grid.features(std::array{0.6, -0.9, 0.25, 1.5}, a);
  grid.features(std::array{-0.6, 0.9, -0.25, -1.5}, b);
  double norm = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], -b[k]) << k;
    norm += std::abs(a[k]);
  }
  EXPECT_GT(norm, 0.1);  // not odd by being zero
  grid.features(std::array{0.6, -0.9, kPi - 1e-6, 7.0}, a);
  grid.features(std::array{0.6, -0.9, -kPi + 1e-6, 7.0}, b);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a[k], b[k], 1e-12);
    EXPECT_LT(std::abs(a[k]), 1e-12);
  }
}

// Local: a feature pairs the units at c and -c, so it is small wherever q is four spacings or
// more from both (each normalized Gaussian is then below e^-8 over the nearest unit's share).
// That is what the grid is for: a kick at the track end moves the policy near where the pole
// was, not at every upright state as the linear features' weights do.
TEST(CartPoleRbf, UprightGridFeaturesAreLocal) {
  constexpr double kTrack = 2.4;
  RbfGrid g;
  g.upright_grid = 9;
  const UprightGrid grid(g, kTrack);
  ASSERT_EQ(grid.dim(), 40);
  const double spacing = 2.0 * g.upright_grid_range / 8;
  // Unit k of the 9 x 9 grid (first axis fastest) sits at ((k % 9 - 4), (k / 9 - 4)) spacings.
  std::vector<double> f(40);
  int far_checked = 0;
  for (double q0 = -2.0; q0 <= 2.0; q0 += 0.25) {
    for (double q1 = -2.0; q1 <= 2.0; q1 += 0.25) {
      grid.features(
          std::array{0.0, 0.0, q0 * g.upright_theta_scale, q1 * g.upright_theta_dot_scale}, f);
      for (int k = 0; k < 40; ++k) {
        const double c0 = (k % 9 - 4) * spacing;
        const double c1 = (k / 9 - 4) * spacing;
        const double d_plus = std::hypot(q0 - c0, q1 - c1);
        const double d_minus = std::hypot(q0 + c0, q1 + c1);
        if (std::min(d_plus, d_minus) >= 4 * spacing) {
          EXPECT_LT(std::abs(f[k]), 1e-3) << q0 << " " << q1 << " " << k;
          ++far_checked;
        }
      }
    }
  }
  EXPECT_GT(far_checked, 1000);
}

TEST(CartPoleRbf, TheUprightGridAddsHalfItsUnitsLastAndRefusesBadKeys) {
  RbfGrid g;
  const int grid_units = g.x * g.x_dot * g.theta * g.theta_dot;
  EXPECT_EQ(upright_grid_dim(g), 0);
  g.upright_linear = true;
  g.upright_grid = 9;
  EXPECT_EQ(upright_grid_dim(g), 40);
  EXPECT_EQ(rbf_code_dim(g), grid_units + kUprightFeatures + 40);
  g.upright_grid_cart = true;
  EXPECT_EQ(upright_grid_dim(g), 9 * 9 * 9 * 9 / 2);
  g.upright_grid_odd = false;  // the whole grid: every unit
  EXPECT_EQ(upright_grid_dim(g), 9 * 9 * 9 * 9);
  g.upright_grid_cart = false;
  EXPECT_EQ(rbf_code_dim(g), grid_units + kUprightFeatures + 81);
  RbfGrid bad;
  bad.upright_grid = 1;
  EXPECT_NE(message(bad).find("task.rbf.upright_grid"), std::string::npos) << message(bad);
  bad.upright_grid = 12;  // 12^4 = 20,736 units
  bad.upright_grid_cart = true;
  EXPECT_NE(message(bad).find("task.rbf.upright_grid"), std::string::npos) << message(bad);
  bad.upright_grid_cart = false;  // 144: fine on two axes
  EXPECT_EQ(message(bad), "no error");
  bad.upright_grid = 11;  // 11^4 = 14,641 units: the whole grid fits, as its odd half does
  bad.upright_grid_cart = true;
  bad.upright_grid_odd = false;
  EXPECT_EQ(message(bad), "no error");
  for (const double range : {0.0, -1.0, std::nan("")}) {
    RbfGrid r;
    r.upright_grid_range = range;
    EXPECT_NE(message(r).find("task.rbf.upright_grid_range"), std::string::npos) << range;
  }
  RbfGrid off;
  EXPECT_THROW(UprightGrid(off, 2.4), std::invalid_argument);
}

// The scaled energy's closed form: -1 hanging at rest, 0 upright at rest and at the bottom of the
// swing that just reaches upright (theta_dot^2 = 3 g / l), and constant along a swing about a
// fixed pivot, theta_ddot = 3 g sin(theta) / (4 l), integrated here by RK4.
TEST(CartPoleRbf, ScaledPoleEnergyIsMinusOneHangingZeroUprightAndConstantAlongASwing) {
  constexpr double kL = 0.5;
  constexpr double kG = 9.8;
  EXPECT_DOUBLE_EQ(scaled_pole_energy(kPi, 0.0, kL, kG), -1.0);
  EXPECT_DOUBLE_EQ(scaled_pole_energy(-kPi, 0.0, kL, kG), -1.0);
  EXPECT_DOUBLE_EQ(scaled_pole_energy(0.0, 0.0, kL, kG), 0.0);
  EXPECT_NEAR(scaled_pole_energy(kPi, std::sqrt(3 * kG / kL), kL, kG), 0.0, 1e-15);
  EXPECT_EQ(scaled_pole_energy(0.7, -2.0, kL, kG), scaled_pole_energy(-0.7, 2.0, kL, kG));
  auto accel = [](double th) { return 3 * kG * std::sin(th) / (4 * kL); };
  double th = 2.5;
  double w = 1.0;
  const double e0 = scaled_pole_energy(th, w, kL, kG);
  constexpr double kStep = 1e-3;  // [s]
  double drift = 0.0;
  for (int i = 0; i < 5000; ++i) {  // 5 s, several swings
    const double k1t = w, k1w = accel(th);
    const double k2t = w + 0.5 * kStep * k1w, k2w = accel(th + 0.5 * kStep * k1t);
    const double k3t = w + 0.5 * kStep * k2w, k3w = accel(th + 0.5 * kStep * k2t);
    const double k4t = w + kStep * k3w, k4w = accel(th + kStep * k3t);
    th += kStep / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    w += kStep / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    drift = std::max(drift, std::abs(scaled_pole_energy(th, w, kL, kG) - e0));
  }
  EXPECT_LT(drift, 1e-9);
  EXPECT_GT(std::abs(w), 0.0);
}

// The energy code is a normalized code over e times the phase theta_dot cos(theta) /
// theta_dot_max: its units sum to the phase, the largest is the centre nearest e, it is odd bit
// for bit under state -> -state, and gated it vanishes at upright while equal to the ungated one
// times 1 - g(theta) elsewhere.
TEST(CartPoleRbf, TheEnergyCodeIsANormalizedEnergyCodeTimesThePhaseAndOdd) {
  constexpr double kL = 0.5;
  constexpr double kG = 9.8;
  RbfGrid g;
  g.energy = 7;  // centres -1, -0.75, ..., 0.5
  const EnergyCode code(g, kL, kG);
  ASSERT_EQ(code.dim(), 7);
  std::vector<double> f(7);
  std::vector<double> m(7);
  int checked = 0;
  for (double th = -3.1; th <= 3.1; th += 0.37) {
    for (double w = -7.5; w <= 7.5; w += 1.1) {
      const std::array state{0.4, -0.3, th, w};
      code.features(state, f);
      const double phase = w * std::cos(th) / g.theta_dot_max;
      double sum = 0.0;
      for (const double v : f) sum += v;
      EXPECT_NEAR(sum, phase, 1e-14);
      const double e = scaled_pole_energy(th, w, kL, kG);
      if (std::abs(phase) > 1e-3 && e > -1.0 && e < 0.5) {
        const auto nearest = static_cast<std::ptrdiff_t>(std::lround((e + 1.0) / 0.25));
        const auto largest =
            std::max_element(f.begin(), f.end(),
                             [](double a, double b) { return std::abs(a) < std::abs(b); }) -
            f.begin();
        EXPECT_EQ(largest, nearest) << th << " " << w;
        ++checked;
      }
      code.features(std::array{-0.4, 0.3, -th, -w}, m);
      for (std::size_t k = 0; k < f.size(); ++k) EXPECT_EQ(m[k], -f[k]);
    }
  }
  EXPECT_GT(checked, 50);
  RbfGrid gated = g;
  gated.energy_gated = true;
  const EnergyCode gcode(gated, kL, kG);
  gcode.features(std::array{0.0, 0.0, 0.0, 3.0}, m);
  for (const double v : m) EXPECT_EQ(v, 0.0);
  const std::array tilted{0.1, 0.2, 1.2, -2.5};
  code.features(tilted, f);
  gcode.features(tilted, m);
  const double keep = 1.0 - upright_gate(1.2, g.gate_power);
  for (std::size_t k = 0; k < f.size(); ++k) EXPECT_NEAR(m[k], keep * f[k], 1e-15);
}

TEST(CartPoleRbf, TheEnergyCodeAddsItsCentresLastAndRefusesBadKeys) {
  RbfGrid g;
  const int grid_units = g.x * g.x_dot * g.theta * g.theta_dot;
  EXPECT_EQ(rbf_code_dim(g), grid_units);
  g.energy = 5;
  g.upright_linear = true;
  g.upright_grid = 9;
  EXPECT_EQ(rbf_code_dim(g), grid_units + kUprightFeatures + 40 + 5);
  for (const int n : {1, -3}) {
    RbfGrid bad;
    bad.energy = n;
    EXPECT_NE(message(bad).find("task.rbf.energy "), std::string::npos) << message(bad);
  }
  for (const double lo : {std::nan(""), HUGE_VAL}) {
    RbfGrid bad;
    bad.energy_lo = lo;
    EXPECT_NE(message(bad).find("task.rbf.energy_lo"), std::string::npos) << message(bad);
  }
  for (const double hi : {-1.0, -2.0, std::nan("")}) {
    RbfGrid bad;
    bad.energy_hi = hi;
    EXPECT_NE(message(bad).find("task.rbf.energy_hi"), std::string::npos) << message(bad);
  }
  RbfGrid huge;
  huge.energy = 2000000000;  // two billion inputs: refused, not allocated
  EXPECT_NE(message(huge).find("task.rbf.energy must be <= 16384"), std::string::npos)
      << message(huge);
  huge.energy = 16384;
  EXPECT_EQ(message(huge), "no error");
  RbfGrid off;
  EXPECT_THROW(EnergyCode(off, 0.5, 9.8), std::invalid_argument);
  off.energy = 3;
  EXPECT_THROW(EnergyCode(off, 0.0, 9.8), UsageError);
}

// Over (e, x_dot) the code is the energy code times a normalized code of the cart's speed: summed
// over the cart's axis it is the energy code (the factors are normalized), and under state ->
// -state unit (k, j) takes minus the value of unit (k, m - 1 - j) (e is even, x_dot odd).
TEST(CartPoleRbf, TheCartEnergyCodeSumsOverTheCartAxisToTheEnergyCode) {
  constexpr double kL = 0.5;
  constexpr double kG = 9.8;
  RbfGrid g;
  g.energy = 5;
  const EnergyCode plain(g, kL, kG);
  g.energy_cart = 3;
  const EnergyCode cart(g, kL, kG);
  ASSERT_EQ(cart.dim(), 15);
  EXPECT_EQ(energy_code_dim(g), 15);
  std::vector<double> f1(5);
  std::vector<double> f2(15);
  std::vector<double> m2(15);
  for (const auto& state : {std::array{0.4, -0.3, 2.0, 3.5}, std::array{-1.0, 2.2, -0.4, -1.5},
                            std::array{0.0, 0.7, 3.0, 6.0}}) {
    plain.features(state, f1);
    cart.features(state, f2);
    cart.features(std::array{-state[0], -state[1], -state[2], -state[3]}, m2);
    for (int k = 0; k < 5; ++k) {
      double over_cart = 0.0;
      for (int j = 0; j < 3; ++j) {
        const auto u = static_cast<std::size_t>(k + 5 * j);
        over_cart += f2[u];
        EXPECT_NEAR(m2[static_cast<std::size_t>(k + 5 * (2 - j))], -f2[u], 1e-15) << k << j;
      }
      EXPECT_NEAR(over_cart, f1[static_cast<std::size_t>(k)], 1e-15) << k;
    }
  }
  RbfGrid bad;
  bad.energy = 5;
  bad.energy_cart = 1;
  EXPECT_NE(message(bad).find("task.rbf.energy_cart must be"), std::string::npos) << message(bad);
  bad.energy = 0;
  bad.energy_cart = 3;
  EXPECT_NE(message(bad).find("needs task.rbf.energy > 0"), std::string::npos) << message(bad);
  bad.energy = 200;
  bad.energy_cart = 100;  // 20,000 inputs
  EXPECT_NE(message(bad).find("exceed 16384"), std::string::npos) << message(bad);
  bad.energy_cart = 80;  // 16,000
  EXPECT_EQ(message(bad), "no error");
}

// A grid whose units would not fit in memory (or in an int) is a usage error naming the keys,
// before anything is allocated: 10^8 centres on one axis, or four axes of 2^16 each (whose
// product overflows 64 bits unless checked axis by axis).
TEST(CartPoleRbf, AGridBeyondTheLimitIsRefusedBeforeItIsBuilt) {
  RbfGrid g;
  g.theta = 100000000;
  EXPECT_NE(message(g).find("task.rbf.x * x_dot * theta * theta_dot"), std::string::npos)
      << message(g);
  RbfGrid wide;
  wide.x = wide.x_dot = wide.theta = wide.theta_dot = 1 << 16;
  EXPECT_NE(message(wide).find("exceed 1048576"), std::string::npos) << message(wide);
  RbfGrid fits;  // 2^20 exactly
  fits.x = fits.x_dot = fits.theta = fits.theta_dot = 32;
  EXPECT_EQ(message(fits), "no error");
  fits.theta_dot = 33;
  EXPECT_NE(message(fits), "no error");
}

}  // namespace
}  // namespace cac::tasks
