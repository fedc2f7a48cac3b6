// Validation of the cart-pole's physical parameters.
#include "cac/sim/cartpole_types.h"

#include <cmath>
#include <string>

#include "cac/base/error.h"
#include "cac/base/number.h"

namespace cac::sim {

namespace {
void require_positive(const char* name, double v) {
  if (!(std::isfinite(v) && v > 0.0)) {
    throw UsageError(std::string("cart-pole parameter ") + name + " must be finite and > 0, got " +
                     format_double(v));
  }
}
void require_non_negative(const char* name, double v) {
  if (!(std::isfinite(v) && v >= 0.0)) {
    throw UsageError(std::string("cart-pole parameter ") + name + " must be finite and >= 0, got " +
                     format_double(v));
  }
}
}  // namespace

void CartPoleParams::validate() const {
  require_positive("cart_mass", cart_mass);
  require_positive("pole_mass", pole_mass);
  require_positive("pole_half_length", pole_half_length);
  require_positive("gravity", gravity);
  require_non_negative("cart_friction", cart_friction);
  require_non_negative("pole_friction", pole_friction);
}

}  // namespace cac::sim
