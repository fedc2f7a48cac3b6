// The actor codes rbf and rbf-odd (issue 11, the slow mode): a normalized Gaussian grid over
// the (already scaled) observation, and its odd part, so that the policy keeps the mirror
// symmetry of a linear actor without bias.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "cac/core/actor_code.h"
#include "cac/core/rbf_code.h"

namespace cac::core {

struct GridCodeParams {
  int centres = 7;     // Gaussian centres per observation dimension, evenly over +-range
  double range = 2.0;  // [observation units] outer centres; each width is the centre spacing

  // Throws cac::UsageError naming prefix + the bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("centres", centres, "centres per observation dimension over +-range [count >= 2]");
    v("range", range, "outer centres at +-range, width = spacing [observation units]");
  }
};

// rbf: b(x), the normalized grid, sum_k b_k = 1 (so it can learn a constant push): centres^obs
// inputs. odd: f_k = b_k(x) - b_k(-x), every policy tanh(w.f) is odd, pi(-x) = -pi(x): half of
// that count rounded down (the grid's units pair with their mirror images; an odd count's
// centre unit is its own mirror, f = 0, and is dropped).
class GridCode final : public ActorCode {
 public:
  // Throws cac::UsageError "centres: ..." if centres^obs_dim > kMaxActorCodeUnits.
  GridCode(const GridCodeParams& p, int obs_dim, bool odd);

  int dim() const override { return dim_; }
  void encode(std::span<const double> obs, std::span<double> out) const override;

 private:
  RbfCode rbf_;
  bool odd_;
  int dim_;
  // Scratch of odd: b(x), b(-x) and -x.
  mutable std::vector<double> plus_, minus_, negated_;
};

}  // namespace cac::core
