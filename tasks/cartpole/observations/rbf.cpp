// The observation code rbf: a normalized Gaussian grid over (x, x_dot, wrapped theta,
// theta_dot) (tasks/cartpole/cartpole_rbf.h), optionally with the gated upright linear and
// quadratic features, the upright local grid and the swing's energy code; its keys are
// task.rbf.*.
#include <memory>
#include <span>

#include "cac/base/params.h"
#include "cac/core/rbf_code.h"
#include "cac/tasks/cartpole/cartpole_rbf.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/observations/registry.h"

namespace cac::tasks {

namespace {

class Rbf final : public ObservationCode {
 public:
  explicit Rbf(const CartPoleTaskParams& p)
      : p_(p), g_(rbf_grid(p)), code_(cartpole_rbf_code(g_, p.fail_x)) {
    require_start_inside_track(p);
    if (g_.upright_grid > 0) upright_grid_ = std::make_unique<UprightGrid>(g_, p.fail_x);
    if (g_.energy > 0) {
      energy_ = std::make_unique<EnergyCode>(g_, p.physics.pole_half_length, p.physics.gravity);
    }
  }
  int dim() const override { return rbf_code_dim(g_); }
  void observe(const ObservationInput& in, std::span<double> out) override {
    const auto v = noisy_state(in, p_);
    const auto grid_units = static_cast<std::size_t>(code_.units());
    code_.encode(v, out.first(grid_units));
    std::size_t next = grid_units;
    if (g_.upright_linear) {
      upright_features(g_, p_.fail_x, v, out.subspan(next, kUprightFeatures));
      next += kUprightFeatures;
    }
    if (g_.upright_quadratic) {
      upright_quadratic_features(g_, p_.fail_x, v, out.subspan(next, kUprightQuadraticFeatures));
      next += kUprightQuadraticFeatures;
    }
    if (upright_grid_) {
      const auto n = static_cast<std::size_t>(upright_grid_->dim());
      upright_grid_->features(v, out.subspan(next, n));
      next += n;
    }
    if (energy_) energy_->features(v, out.subspan(next, static_cast<std::size_t>(energy_->dim())));
  }

 private:
  CartPoleTaskParams p_;
  RbfGrid g_;
  core::RbfCode code_;
  std::unique_ptr<UprightGrid> upright_grid_;  // null unless task.rbf.upright_grid > 0
  std::unique_ptr<EnergyCode> energy_;         // null unless task.rbf.energy > 0
};

}  // namespace

ObservationPart rbf_observation_part() {
  return {"rbf",
          "a normalized Gaussian grid over (x, x_dot, theta, theta_dot), with gated upright "
          "features (keys rbf.*)",
          [] { return make_params_box<RbfObservationParams>(); },
          [](const CartPoleTaskParams& task) -> std::unique_ptr<ObservationCode> {
            return std::make_unique<Rbf>(task);
          }};
}

}  // namespace cac::tasks
