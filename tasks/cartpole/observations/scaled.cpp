// The observation code scaled (the paper's): (theta, theta_dot) [and (x - x_origin, x_dot)]
// divided by their scales, plus Gaussian noise in scaled units.
#include <memory>
#include <span>

#include "cac/base/params.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/observations/registry.h"

namespace cac::tasks {

namespace {

class Scaled final : public ObservationCode {
 public:
  explicit Scaled(const CartPoleTaskParams& p) : p_(p) {}
  int dim() const override { return p_.observe_cart ? 4 : 2; }
  void observe(const ObservationInput& in, std::span<double> out) override {
    const sim::CartPoleState& s = in.state;
    std::size_t i = 0;
    if (p_.observe_cart) {
      out[i++] = (s.x - in.track_origin) / p_.x_scale;
      out[i++] = s.x_dot / p_.x_dot_scale;
    }
    out[i++] = s.theta / p_.theta_scale;  // not wrapped: the balancing tasks' angle
    out[i++] = s.theta_dot / p_.theta_dot_scale;
    if (p_.obs_noise_std > 0.0) {
      for (double& o : out) o += p_.obs_noise_std * in.noise.normal();
    }
  }

 private:
  CartPoleTaskParams p_;
};

}  // namespace

ObservationPart scaled_observation_part() {
  return {"scaled", "(theta, theta_dot) [and the cart's (x, x_dot)] over their scales, plus noise",
          [] { return make_params_box<NoParams>(); },
          [](const CartPoleTaskParams& task) -> std::unique_ptr<ObservationCode> {
            return std::make_unique<Scaled>(task);
          }};
}

}  // namespace cac::tasks
