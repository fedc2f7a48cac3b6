// A fixed local code of the observation for the actor only (issue 11, the slow mode): a
// normalized Gaussian grid over the (already scaled) observation, optionally made odd so the
// policy keeps the mirror symmetry of a linear actor without bias, or the observation's first
// inputs only (the rest are for the critic: a value code the actor must not read). The critic
// sees the raw input.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "base/enum_names.h"
#include "core/rbf_code.h"

namespace cac::core {

enum class ActorCodeKind {
  None,    // the actor reads the observation itself (the paper)
  Rbf,     // the normalized Gaussian grid b(x): sum_k b_k = 1, so it can learn a constant push
  RbfOdd,  // f_k = b_k(x) - b_k(-x): every policy tanh(w.f) is odd, pi(-x) = -pi(x)
  Prefix,  // the first `inputs` observation values, unchanged; the rest reach the critic only
};
constexpr auto enum_names(ActorCodeKind) {
  return std::array{EnumName{ActorCodeKind::None, "none"}, EnumName{ActorCodeKind::Rbf, "rbf"},
                    EnumName{ActorCodeKind::RbfOdd, "rbf-odd"},
                    EnumName{ActorCodeKind::Prefix, "prefix"}};
}
constexpr std::string_view enum_noun(ActorCodeKind) { return "actor code"; }

struct ActorCodeParams {
  ActorCodeKind kind = ActorCodeKind::None;
  int centres = 7;     // Gaussian centres per observation dimension, evenly over +-range
  double range = 2.0;  // [observation units] outer centres; each width is the centre spacing
  int inputs = 0;      // prefix: how many leading observation values the actor reads [count]

  // Throws cac::UsageError naming prefix + the bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("kind", kind,
      "actor input: none (the observation) | rbf (Gaussian grid) | rbf-odd (grid made odd) | "
      "prefix (the first `inputs` observation values)");
    v("centres", centres, "rbf: centres per observation dimension over +-range [count >= 2]");
    v("range", range, "rbf: outer centres at +-range, width = spacing [observation units]");
    v("inputs", inputs,
      "prefix: the actor reads observation values 0..inputs-1, the critic all [1..obs count]");
  }
};

// The most inputs a code may give the actor: centres^obs_dim beyond it is refused (a grid over
// a large observation, e.g. the 162 boxes, is not what this code is for).
inline constexpr int kMaxActorCodeUnits = 16384;

class ActorCode {
 public:
  // Throws cac::UsageError "actor_code.centres: ..." if centres^obs_dim > kMaxActorCodeUnits,
  // "actor_code.inputs: ..." for a prefix longer than the observation.
  ActorCode(const ActorCodeParams& p, int obs_dim);

  // Inputs the actor gets: centres^obs_dim (rbf), or half of that rounded down (rbf-odd: the
  // grid's units pair with their mirror images; an odd count's centre unit is its own mirror,
  // f = 0, and is dropped), or `inputs` (prefix).
  int dim() const { return dim_; }
  // The code of obs into out (size dim()). Allocates nothing; std::invalid_argument on a wrong
  // size or a non-finite input.
  void encode(std::span<const double> obs, std::span<double> out) const;

 private:
  ActorCodeKind kind_;
  std::optional<RbfCode> rbf_;  // the grid of rbf and rbf-odd
  int dim_ = 0;
  int obs_dim_ = 0;
  // Scratch of rbf-odd: b(x), b(-x) and -x.
  mutable std::vector<double> plus_, minus_, negated_;
};

// The actor's input code of cfg-like params, or none for kind = none.
std::optional<ActorCode> make_actor_code(const ActorCodeParams& p, int obs_dim);

}  // namespace cac::core
