// The registered observation codes, in the order of --help and messages: one line each, naming
// the part function its .cpp defines (so no registration depends on static initialisation).
#include "cac/tasks/cartpole/observations/registry.h"

#include "cac/tasks/cartpole/cartpole_task.h"

namespace cac::tasks {

#define CAC_OBSERVATIONS(OBS) \
  OBS(scaled_observation_part) \
  OBS(boxes_observation_part) \
  OBS(trig_observation_part) \
  OBS(rbf_observation_part) \
  // (end of the list: a new observation code is one line above, ending in a backslash)

CAC_DECLARE_PARTS(ObservationPart, CAC_OBSERVATIONS)

const PartList<ObservationPart>& observation_parts() {
  static const PartList<ObservationPart> kParts =
      CAC_PART_LIST(ObservationPart, "observation", CAC_OBSERVATIONS);
  return kParts;
}

std::unique_ptr<ObservationCode> make_observation(const CartPoleTaskParams& task) {
  return observation_parts().of(task.observation).make(task);
}

std::array<double, 4> noisy_state(const ObservationInput& in, const CartPoleTaskParams& p) {
  const sim::CartPoleState& s = in.state;
  std::array<double, 4> v{s.x - in.track_origin, s.x_dot, in.pole_angle, s.theta_dot};
  if (p.obs_noise_std > 0.0) {
    const std::array<double, 4> scale{p.x_scale, p.x_dot_scale, p.theta_scale, p.theta_dot_scale};
    for (std::size_t k = 0; k < v.size(); ++k)
      v[k] += scale[k] * p.obs_noise_std * in.noise.normal();
  }
  return v;
}

}  // namespace cac::tasks
