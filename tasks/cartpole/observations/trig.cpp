// The observation code trig: (x, x_dot, sin theta, cos theta, theta_dot), x and the velocities
// scaled, the noise added to the angle.
#include <cmath>
#include <memory>
#include <span>

#include "cac/base/params.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/observations/registry.h"

namespace cac::tasks {

namespace {

constexpr int kTrigObservationDim = 5;  // x, x_dot, sin theta, cos theta, theta_dot

class Trig final : public ObservationCode {
 public:
  explicit Trig(const CartPoleTaskParams& p) : p_(p) { require_start_inside_track(p); }
  int dim() const override { return kTrigObservationDim; }
  void observe(const ObservationInput& in, std::span<double> out) override {
    const auto v = noisy_state(in, p_);
    out[0] = v[0] / p_.x_scale;
    out[1] = v[1] / p_.x_dot_scale;
    out[2] = std::sin(v[2]);
    out[3] = std::cos(v[2]);
    out[4] = v[3] / p_.theta_dot_scale;
  }

 private:
  CartPoleTaskParams p_;
};

}  // namespace

ObservationPart trig_observation_part() {
  return {"trig", "(x, x_dot, sin theta, cos theta, theta_dot), scaled, plus noise",
          [] { return make_params_box<NoParams>(); },
          [](const CartPoleTaskParams& task) -> std::unique_ptr<ObservationCode> {
            return std::make_unique<Trig>(task);
          }};
}

}  // namespace cac::tasks
