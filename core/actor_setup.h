// The actor of the actor-critic agent as configured: its parameters and the code of the
// observation it reads (agent.actor.*, agent.actor_code.*), shared by the algorithms that drive
// it (cac, pg). Light: no Eigen, no registered part's header.
#pragma once

#include <string_view>

#include "cac/base/params_box.h"
#include "cac/core/actor_params.h"

namespace cac::core {

struct ActorSetup {
  ActorSetup();  // no code: the actor reads the observation (the paper)

  ActorParams actor;
  Choice code;  // of core/codes/registry.h

  // Throws cac::UsageError naming prefix + the first bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v.alias("actor_time_rule", "actor.time_rule");  // 0.2.0's names
    v.alias("tau_a", "actor.tau_a");
    v.alias("tau_n", "actor.tau_n");
    v.nested("actor", actor);
    v.choice("actor_code", code,
             "a fixed local code of the observation the actor reads instead of it (the critic "
             "reads the observation)");
  }
};

}  // namespace cac::core
