// The engine, integrator and actuation messages, and the engine factory.
#include "cac/sim/cartpole_engine.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "cac/base/error.h"
#include "cac/sim/analytic_cartpole.h"
#include "cac/sim/bullet_cartpole.h"
#include "cac/sim/compact_bullet_cartpole.h"

namespace cac::sim {

std::string enum_unknown_message(Integrator, std::string_view /*what*/, std::string_view text) {
  return "unknown integrator '" + std::string(text) + "' (expected semi-implicit, euler or rk4)";
}

std::string enum_unknown_message(Engine, std::string_view what, std::string_view text) {
  return std::string(what) + ": unknown engine '" + std::string(text) + "' (bullet | analytic)";
}

std::string enum_unknown_message(Actuation, std::string_view what, std::string_view text) {
  return std::string(what) + ": unknown actuation '" + std::string(text) +
         "' (expected force or acceleration)";
}

bool finite(const CartPoleState& s) {
  return std::isfinite(s.x) && std::isfinite(s.x_dot) && std::isfinite(s.theta) &&
         std::isfinite(s.theta_dot);
}

std::unique_ptr<CartPoleEngine> make_engine(Engine engine, Integrator integrator,
                                            const CartPoleParams& params, BulletBody body) {
  switch (engine) {
    case Engine::Analytic:
      return std::make_unique<AnalyticCartPole>(params, integrator);
    case Engine::Bullet: {
      if (integrator == Integrator::ExplicitEuler) {
        throw UsageError(
            "bullet engine: integrator euler is not available (Bullet integrates semi-implicit "
            "or rk4); use --engine analytic for explicit Euler");
      }
      BulletOptions options;
      options.rk4 = integrator == Integrator::RK4;
      if (body == BulletBody::PerThread && options.direct()) {
        return std::make_unique<CompactBulletCartPole>(params, options);
      }
      return std::make_unique<BulletCartPole>(params, options);
    }
  }
  throw std::logic_error("make_engine: engine outside its name table");
}

}  // namespace cac::sim
