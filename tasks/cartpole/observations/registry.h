// The registered observation codes of the cart-pole (task.observation): one entry each in
// tasks/cartpole/observations/registry.cpp.
#pragma once

#include <memory>
#include <string_view>

#include "cac/base/part_list.h"
#include "cac/tasks/cartpole/observation.h"

namespace cac::tasks {

struct ObservationPart {
  std::string_view name;     // the value of task.observation
  std::string_view summary;  // one line for --help and docs
  std::unique_ptr<ParamsBox> (*params)();
  // The code of a task with these params (`task.observation` holds the part's own, validated).
  // Throws UsageError "task.KEY ..." for a task it cannot observe.
  std::unique_ptr<ObservationCode> (*make)(const CartPoleTaskParams& task);
};

const PartList<ObservationPart>& observation_parts();

// The code `task.observation` chooses. Throws UsageError naming the key.
std::unique_ptr<ObservationCode> make_observation(const CartPoleTaskParams& task);

}  // namespace cac::tasks
