// Activation functions of every learning unit (critic and actor), selectable by name.
// Both are tanh-shaped; the rational one is the reference code's cheap approximation.
#pragma once

#include <string_view>

namespace cac::core {

enum class Activation {
  RationalTanh,  // 1.2*z*(27+z^2)/(27+9z^2) on |z|<=3, saturating at +-1.2 (reference code)
  Tanh,          // std::tanh
};

// "rational-tanh" | "tanh". Throws cac::UsageError naming the bad value otherwise.
Activation parse_activation(std::string_view name);

// The canonical name accepted by parse_activation.
std::string_view activation_name(Activation a);

double activate(Activation a, double z);

// The true derivative d phi / dz. (The reference code's derivative of its rational tanh is
// 1.2x too large: 1.44 at z = 0 instead of 1.2. We do not reproduce that; see docs/learner.md.)
double activate_derivative(Activation a, double z);

}  // namespace cac::core
