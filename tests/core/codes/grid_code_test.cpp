// Tests of the actor codes rbf and rbf-odd through the registry: the grid's size and layout,
// the partition of unity of rbf, the exact oddness of rbf-odd and its closed form
// b(x) - b(-x), an odd policy through it, and refused parameters.
#include "cac/core/codes/grid_code.h"

#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cac/base/error.h"
#include "cac/base/params.h"
#include "cac/base/rng.h"
#include "cac/core/codes/registry.h"

namespace cac::core {
namespace {

// The registered code `kind` with a grid of `centres` over +-range, for obs_dim inputs.
std::unique_ptr<ActorCode> grid(const char* kind, int centres, double range, int obs_dim) {
  Choice c(actor_code_parts(), kind);
  c.as<GridCodeParams>() = GridCodeParams{centres, range};
  return make_actor_code(c, obs_dim);
}

std::vector<double> code_of(const ActorCode& c, std::array<double, 2> x) {
  std::vector<double> out(static_cast<std::size_t>(c.dim()));
  c.encode(x, out);
  return out;
}

TEST(ActorCode, NoneGivesNoCode) {
  EXPECT_EQ(make_actor_code(Choice(actor_code_parts(), "none"), 2), nullptr);
}

TEST(ActorCode, RbfIsAPartitionOfUnityOverTheGrid) {
  const auto c = grid("rbf", 7, 2.0, 2);
  EXPECT_EQ(c->dim(), 49);
  for (const auto& x : {std::array{0.0, 0.0}, std::array{1.3, -0.4}, std::array{-9.0, 5.0}}) {
    const auto b = code_of(*c, x);
    EXPECT_NEAR(std::accumulate(b.begin(), b.end(), 0.0), 1.0, 1e-14);
  }
}

// Centres at -range + k spacing, width = spacing: the 1-D code at a centre, in closed form.
TEST(ActorCode, RbfAtACentreMatchesTheClosedForm) {
  const auto c = grid("rbf", 3, 1.0, 1);  // centres -1, 0, 1, width 1
  std::vector<double> b(3);
  const std::array x{1.0};
  c->encode(x, b);
  const double g1 = std::exp(-0.5), g2 = std::exp(-2.0);  // distances 1 and 2 widths
  const double sum = 1.0 + g1 + g2;
  EXPECT_NEAR(b[0], g2 / sum, 1e-15);
  EXPECT_NEAR(b[1], g1 / sum, 1e-15);
  EXPECT_NEAR(b[2], 1.0 / sum, 1e-15);
}

// rbf-odd is f_i(x) = b_i(x) - b_i(-x) for the first half of the grid's units; by the grid's
// mirror symmetry b_i(-x) = b_{N-1-i}(x) (the closed form checked here), and f(-x) = -f(x)
// exactly, for even and odd centre counts.
TEST(ActorCode, RbfOddIsTheGridsOddPartAndIsExactlyOdd) {
  Rng rng(5);
  for (int centres : {6, 7}) {
    const auto odd = grid("rbf-odd", centres, 2.0, 2);
    const auto full = grid("rbf", centres, 2.0, 2);
    EXPECT_EQ(odd->dim(), centres * centres / 2);
    for (int k = 0; k < 20; ++k) {
      const std::array x{rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)};
      const auto f = code_of(*odd, x);
      const auto fm = code_of(*odd, {-x[0], -x[1]});
      const auto b = code_of(*full, x);
      for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_EQ(fm[i], -f[i]) << centres << " " << i;
        EXPECT_NEAR(f[i], b[i] - b[b.size() - 1 - i], 1e-15) << centres << " " << i;
      }
    }
  }
}

// Any weights give an odd policy tanh(w.f): pi(-x) = -pi(x), as a linear actor without bias.
TEST(ActorCode, EveryPolicyThroughTheOddCodeIsOdd) {
  const auto c = grid("rbf-odd", 5, 1.5, 2);
  Rng rng(9);
  std::vector<double> w(static_cast<std::size_t>(c->dim()));
  for (double& v : w) v = rng.uniform(-2.0, 2.0);
  const auto pi = [&](std::array<double, 2> x) {
    const auto f = code_of(*c, x);
    return std::tanh(std::inner_product(w.begin(), w.end(), f.begin(), 0.0));
  };
  for (int k = 0; k < 20; ++k) {
    const std::array x{rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)};
    EXPECT_EQ(pi({-x[0], -x[1]}), -pi(x));
  }
}

void expect_refused(const char* kind, int centres, double range, int obs_dim,
                    const std::string& key) {
  try {
    (void)grid(kind, centres, range, obs_dim);
    FAIL() << "accepted " << key;
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(ActorCode, BadParametersAreRefusedNamingTheKey) {
  expect_refused("rbf", 1, 2.0, 2, "actor_code.centres");
  expect_refused("rbf", 7, 0.0, 2, "actor_code.range");
  expect_refused("rbf-odd", 7, NAN, 2, "actor_code.range");
  expect_refused("rbf", 3, 2.0, 162, "actor_code.centres");  // 3^162 units
  const auto c = grid("rbf", 3, 2.0, 2);
  std::vector<double> out(3);
  EXPECT_THROW(c->encode(std::array{0.0, 0.0}, out), std::invalid_argument);
}

}  // namespace
}  // namespace cac::core
