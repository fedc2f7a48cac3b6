// The parameters of the mixed actor signal (core/mix_signal.h), apart from it so that
// AgentConfig can hold them without the signal's header.
#pragma once

#include <string_view>

namespace cac::core {

struct SignalMixParams {
  double baseline_weight = 0.0;  // m: the share of r - b [1, in [0, 1]]; 0 = none
  double slow_weight = 0.0;      // w: the slow critic's share of the TD part [1, in [0, 1]]
  double slow_tau_c = 2.0;       // [s] the slow critic's horizon, gamma = exp(-dt/tau)
  double slow_lambda = 0.9;      // its bootstrap lambda per critic.bootstrap_dt_ref seconds

  bool enabled() const { return baseline_weight != 0.0 || slow_weight != 0.0; }
  // Throws cac::UsageError naming prefix + the bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("baseline_weight", baseline_weight,
      "algo cac: share m of r - b (EWMA baseline at pg_baseline_rate[_per_s]) in the actor "
      "signal, (1-m)*delta + m*(r-b); 0 = the TD error alone [0..1]");
    v("slow_weight", slow_weight,
      "algo cac: share w of a second, slow critic's TD error in the TD part, "
      "(1-w)*delta + w*delta_slow; 0 = none [0..1]");
    v("slow_tau_c", slow_tau_c, "signal_mix.slow_weight > 0: the slow critic's tau_c [s]");
    v("slow_lambda", slow_lambda,
      "signal_mix.slow_weight > 0: the slow critic's bootstrap lambda per "
      "critic.bootstrap_dt_ref [0..1]");
  }
};

}  // namespace cac::core
