// The parameters of the cac algorithm's mixed actor signal (core/algos/signal_mix.h), apart
// from it so that CacParams holds them without the signal's header.
#pragma once

#include <string_view>

#include "cac/core/actor_params.h"

namespace cac::core {

struct SignalMixParams {
  double baseline_weight = 0.0;  // m: the share of r - b [1, in [0, 1]]; 0 = none
  double slow_weight = 0.0;      // w: the slow critic's share of the TD part [1, in [0, 1]]
  double slow_tau_c = 2.0;       // [s] the slow critic's horizon, gamma = exp(-dt/tau)
  double slow_lambda = 0.9;      // its bootstrap_lambda (per the critic's bootstrap_dt_ref)
  // The baseline b's EWMA rate, in the unit of the actor's time rule (as pg's).
  double baseline_rate = 1e-3;       // [per step]
  double baseline_rate_per_s = 0.1;  // [1/s]

  bool enabled() const { return baseline_weight != 0.0 || slow_weight != 0.0; }
  // Throws cac::UsageError naming prefix + the bad key.
  void validate(std::string_view prefix, ActorTimeRule rule) const;

  template <class V>
  void visit(V& v, ActorTimeRule rule) {
    v("baseline_weight", baseline_weight,
      "share m of r - b (an EWMA reward baseline) in the actor signal, (1-m)*TD + m*(r-b); "
      "0 = the TD error alone [0..1]");
    v("slow_weight", slow_weight,
      "share w of a second, slow critic's TD error in the TD part, (1-w)*delta + "
      "w*delta_slow; 0 = none [0..1]");
    v("slow_tau_c", slow_tau_c, "slow_weight > 0: the slow critic's tau_c [s]");
    v("slow_lambda", slow_lambda,
      "slow_weight > 0: the slow critic's bootstrap_lambda (per its bootstrap_dt_ref) [0..1]");
    if (rule == ActorTimeRule::PerStep) {
      v("baseline_rate", baseline_rate,
        "baseline_weight > 0: rate beta of the EWMA reward baseline [per step]");
    } else {
      v("baseline_rate_per_s", baseline_rate_per_s,
        "baseline_weight > 0: baseline rate, beta = 1 - exp(-dt*rate) [1/s]");
    }
  }
};

// The mix's keys as visit() lists them under CacParams: they follow the actor's time rule.
struct SignalMixKeys {
  SignalMixParams& mix;
  ActorTimeRule rule;
  template <class V>
  void visit(V& v) {
    mix.visit(v, rule);
  }
};

}  // namespace cac::core
