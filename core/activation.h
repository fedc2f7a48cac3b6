// Activation functions of every learning unit (critic and actor), selectable by name.
// Both are tanh-shaped; the rational one is the reference code's cheap approximation.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "cac/base/enum_names.h"

namespace cac::core {

enum class Activation {
  RationalTanh,  // 1.2*z*(27+z^2)/(27+9z^2) on |z|<=3, saturating at +-1.2 (reference code)
  Tanh,          // std::tanh
};

constexpr auto enum_names(Activation) {
  return std::array{EnumName{Activation::RationalTanh, "rational-tanh"},
                    EnumName{Activation::Tanh, "tanh"}};
}
constexpr std::string_view enum_noun(Activation) { return "activation"; }
// "WHAT: activation: unknown name 'TEXT' (expected rational-tanh | tanh)": the text the CLI
// printed before activations were typed.
std::string enum_unknown_message(Activation, std::string_view what, std::string_view text);

// Rational tanh: amplitude and the knee where it meets its saturation value with zero slope.
inline constexpr double kRationalGain = 1.2;
inline constexpr double kRationalKnee = 3.0;  // at |z| = 3 the rational form equals exactly 1.2

// The three functions run for every critic unit at every step: defined here so they inline into
// the units' loops (a call each cost the two-cue run about a tenth of its time).
inline double activate(Activation a, double z) {
  switch (a) {
    case Activation::Tanh:
      return std::tanh(z);
    case Activation::RationalTanh:
      break;
  }
  if (z >= kRationalKnee) return kRationalGain;
  if (z <= -kRationalKnee) return -kRationalGain;
  const double z2 = z * z;
  return kRationalGain * z * (27.0 + z2) / (27.0 + 9.0 * z2);
}

// phi(z) and phi'(z) at once, bit for bit the values of activate and activate_derivative: the
// learning units need both, and std::tanh then runs once instead of twice.
struct ActivationPair {
  double value;
  double derivative;
};

// The true derivative d phi / dz. (The reference code's derivative of its rational tanh is
// 1.2x too large: 1.44 at z = 0 instead of 1.2. We do not reproduce that; see docs/learner.md.)
inline double activate_derivative(Activation a, double z) {
  switch (a) {
    case Activation::Tanh: {
      const double t = std::tanh(z);
      return 1.0 - t * t;
    }
    case Activation::RationalTanh:
      break;
  }
  if (z >= kRationalKnee || z <= -kRationalKnee) return 0.0;
  // d/dz [z(27+z^2)/(27+9z^2)] = (9 - z^2)^2 / (9 (3 + z^2)^2), so 1.2 at z = 0, 0 at |z| = 3.
  const double z2 = z * z;
  const double num = 9.0 - z2;
  const double den = 3.0 + z2;
  return kRationalGain * num * num / (9.0 * den * den);
}

inline ActivationPair activate_both(Activation a, double z) {
  switch (a) {
    case Activation::Tanh: {
      const double t = std::tanh(z);
      return {t, 1.0 - t * t};
    }
    case Activation::RationalTanh:
      break;
  }
  return {activate(a, z), activate_derivative(a, z)};
}

}  // namespace cac::core
