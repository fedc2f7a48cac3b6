// Tests of the activation functions: reference values, saturation, true derivative.
#include "cac/core/activation.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::core {
namespace {

TEST(Activation, NamesAndTheirMessage) {
  EXPECT_EQ(parse_enum<Activation>("x", "rational-tanh"), Activation::RationalTanh);
  EXPECT_EQ(parse_enum<Activation>("x", "tanh"), Activation::Tanh);
  EXPECT_EQ(enum_name(Activation::RationalTanh), "rational-tanh");
  try {
    parse_enum<Activation>("critic.activation", "sigmoid");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "critic.activation: activation: unknown name 'sigmoid' (expected rational-tanh | tanh)");
  }
}

TEST(Activation, RationalTanhMatchesReferenceFormulaAndSaturates) {
  for (double z : {-2.9, -1.0, -0.1, 0.0, 0.3, 1.7, 2.99}) {
    EXPECT_DOUBLE_EQ(activate(Activation::RationalTanh, z),
                     1.2 * z * (27 + z * z) / (27 + 9 * z * z));
  }
  EXPECT_DOUBLE_EQ(activate(Activation::RationalTanh, 3.0), 1.2);
  EXPECT_EQ(activate(Activation::RationalTanh, 10.0), 1.2);
  EXPECT_EQ(activate(Activation::RationalTanh, -10.0), -1.2);
  // Continuous at the knee.
  EXPECT_NEAR(activate(Activation::RationalTanh, 3.0 - 1e-9), 1.2, 1e-9);
}

// The derivative is the true one (1.2 at 0, not the reference code's 1.44): checked against a
// central difference everywhere, including the tanh branch.
TEST(Activation, DerivativeIsTheTrueDerivative) {
  EXPECT_DOUBLE_EQ(activate_derivative(Activation::RationalTanh, 0.0), 1.2);
  EXPECT_EQ(activate_derivative(Activation::RationalTanh, 4.0), 0.0);
  constexpr double h = 1e-6;
  for (Activation a : {Activation::RationalTanh, Activation::Tanh}) {
    for (double z = -2.95; z < 2.95; z += 0.1) {
      const double fd = (activate(a, z + h) - activate(a, z - h)) / (2 * h);
      EXPECT_NEAR(activate_derivative(a, z), fd, 1e-8) << "z = " << z;
    }
  }
  EXPECT_DOUBLE_EQ(activate_derivative(Activation::Tanh, 0.0), 1.0);
}

TEST(Activation, BothIsBitForBitTheValueAndTheDerivative) {
  // The learning units use activate_both; the paper presets' results must not move by an ulp.
  constexpr int kPoints = 400;
  constexpr double kRange = 4.0;  // past the rational knee at 3
  for (const Activation a : {Activation::Tanh, Activation::RationalTanh}) {
    for (int i = 0; i <= kPoints; ++i) {
      const double z = -kRange + 2.0 * kRange * i / kPoints;
      const ActivationPair p = activate_both(a, z);
      EXPECT_EQ(p.value, activate(a, z)) << z;
      EXPECT_EQ(p.derivative, activate_derivative(a, z)) << z;
    }
  }
}

}  // namespace
}  // namespace cac::core
