// Parameters of the ASE/ACE pair of Barto, Sutton & Anderson (1983), their values by default
// (IEEE SMC 13(5), p. 841: alpha 1000, beta 0.5, gamma 0.95, delta 0.9, lambda 0.8, sigma 0.01).
#pragma once

#include <cmath>
#include <string>

#include "base/error.h"
#include "base/number.h"

namespace cac::core {

struct AseAceParams {
  double alpha = 1000.0;    // ASE step: w += alpha * r_hat * e [1]
  double delta = 0.9;       // ASE trace decay: e = delta e + (1 - delta) y x [per step]
  double noise_std = 0.01;  // ASE Gaussian noise sigma added before the threshold [1]
  double beta = 0.5;        // ACE step: v += beta * r_hat * xbar [1]
  double lambda = 0.8;      // ACE trace decay: xbar = lambda xbar + (1 - lambda) x [per step]
  double gamma = 0.95;      // ACE discount in r_hat = r + gamma p(t) - p(t-1) [per step]

  // Throws cac::UsageError "<prefix>key: ..." naming the first bad field.
  void validate(const std::string& prefix) const {
    auto check = [&](const char* key, double v, double lo, double hi) {
      if (!std::isfinite(v) || v < lo || v > hi) {
        throw UsageError(prefix + key + ": must be in [" + format_double(lo) + ", " +
                         format_double(hi) + "], got " + format_double(v));
      }
    };
    constexpr double kMaxStep = 1e9;  // any finite step is allowed; this only rejects overflow
    check("alpha", alpha, 0.0, kMaxStep);
    check("delta", delta, 0.0, 1.0);
    check("noise_std", noise_std, 0.0, kMaxStep);
    check("beta", beta, 0.0, kMaxStep);
    check("lambda", lambda, 0.0, 1.0);
    check("gamma", gamma, 0.0, 1.0);
  }

  template <class V>
  void visit(V& v) {
    v("alpha", alpha, "ASE step on the eligibility trace [1]");
    v("delta", delta, "ASE eligibility decay per step, in [0, 1]");
    v("noise_std", noise_std, "ASE Gaussian noise std before the sign threshold [1]");
    v("beta", beta, "ACE step on the input trace [1]");
    v("lambda", lambda, "ACE input-trace decay per step, in [0, 1]");
    v("gamma", gamma, "ACE discount per step of the internal reinforcement, in [0, 1]");
  }
};

}  // namespace cac::core
