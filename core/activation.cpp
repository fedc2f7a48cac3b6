// Activation functions: the reference code's clipped rational tanh and std::tanh.
#include "cac/core/activation.h"

#include <cmath>
#include <string>

namespace cac::core {

std::string enum_unknown_message(Activation, std::string_view what, std::string_view text) {
  return std::string(what) + ": activation: unknown name '" + std::string(text) + "' (expected " +
         enum_choices<Activation>() + ")";
}

}  // namespace cac::core
