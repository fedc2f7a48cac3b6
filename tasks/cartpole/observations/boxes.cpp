// The observation code boxes (Barto, Sutton & Anderson 1983): the one-hot code of the noisy
// state's box among the 162 of tasks/cartpole/cartpole_boxes.h.
#include <memory>
#include <span>

#include "cac/base/params.h"
#include "cac/core/box_code.h"
#include "cac/tasks/cartpole/cartpole_boxes.h"
#include "cac/tasks/cartpole/cartpole_task.h"
#include "cac/tasks/cartpole/observations/registry.h"

namespace cac::tasks {

namespace {

class Boxes final : public ObservationCode {
 public:
  explicit Boxes(const CartPoleTaskParams& p)
      : p_(p), code_(cartpole_box_code(p.fail_x, p.fail_theta_deg)) {
    require_start_inside_track(p);
  }
  int dim() const override { return kCartPoleBoxes; }
  void observe(const ObservationInput& in, std::span<double> out) override {
    code_.encode(noisy_state(in, p_), out);
  }

 private:
  CartPoleTaskParams p_;
  core::BoxCode code_;
};

}  // namespace

ObservationPart boxes_observation_part() {
  return {"boxes", "the one-hot code of the 162 boxes of 1983 (the cart always included)",
          [] { return make_params_box<NoParams>(); },
          [](const CartPoleTaskParams& task) -> std::unique_ptr<ObservationCode> {
            return std::make_unique<Boxes>(task);
          }};
}

}  // namespace cac::tasks
