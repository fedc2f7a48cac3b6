// The agent's configuration: which algorithm (agent.algo), with that algorithm's own parameters
// beside it (core/algos/*.h: cac's actor, critic and tau_c; pg's actor and baseline; asace's
// pair). Every key is reachable by --set; only the chosen algorithm's keys exist. Light: no
// part's header, so adding or editing a part rebuilds only what uses that part.
#pragma once

#include <string_view>

#include "cac/base/params_box.h"

namespace cac::core {

struct AgentConfig {
  static constexpr std::string_view kAlgoKey = "algo";  // the selector's key

  AgentConfig();  // cac with its defaults

  Choice algo;  // of core/algos/registry.h

  std::string_view algo_name() const { return algo.name(); }
  // Throws cac::UsageError naming prefix + the first bad key ("agent.actor.noise_std: ...").
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v.choice_inline(kAlgoKey, algo, "learning algorithm");
  }
};

}  // namespace cac::core
