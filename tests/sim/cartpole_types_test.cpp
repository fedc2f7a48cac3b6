// Tests of sim/cartpole_types.cpp: parameter validation names the bad field.
#include "cac/sim/cartpole_types.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::sim {
namespace {

// Returns the UsageError message of validate(), or "" if it passed.
std::string validation_message(const CartPoleParams& p) {
  try {
    p.validate();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CartPoleParams, DefaultsAreTheClassicValuesAndValid) {
  const CartPoleParams p;
  EXPECT_EQ(p.cart_mass, 1.0);
  EXPECT_EQ(p.pole_mass, 0.1);
  EXPECT_EQ(p.pole_half_length, 0.5);
  EXPECT_EQ(p.gravity, 9.8);
  EXPECT_EQ(p.cart_friction, 0.0);
  EXPECT_EQ(p.pole_friction, 0.0);
  EXPECT_EQ(validation_message(p), "");
}

TEST(CartPoleParams, RejectsNonPositiveOrNonFiniteNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    double CartPoleParams::*field;
    const char* name;
    double bad;
  };
  const Case cases[] = {
      {&CartPoleParams::cart_mass, "cart_mass", 0.0},
      {&CartPoleParams::pole_mass, "pole_mass", -0.1},
      {&CartPoleParams::pole_half_length, "pole_half_length", nan},
      {&CartPoleParams::gravity, "gravity", inf},
      {&CartPoleParams::cart_friction, "cart_friction", -1.0},
      {&CartPoleParams::pole_friction, "pole_friction", nan},
  };
  for (const Case& c : cases) {
    CartPoleParams p;
    p.*c.field = c.bad;
    EXPECT_NE(validation_message(p).find(c.name), std::string::npos) << c.name;
  }
}

TEST(CartPoleParams, ZeroFrictionIsValid) {
  CartPoleParams p;
  p.cart_friction = 0.0;
  p.pole_friction = 0.0;
  EXPECT_EQ(validation_message(p), "");
}

}  // namespace
}  // namespace cac::sim
