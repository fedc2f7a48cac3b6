// A fixed local code of the observation that the actor reads instead of the observation (the
// critic still reads the observation; docs/learner.md §3.2): the interface of the registered
// actor codes (core/codes/registry.h). Kind none is the paper: the actor reads the observation.
#pragma once

#include <span>

namespace cac::core {

// The most inputs a code may give the actor: a grid over a large observation (e.g. the 162
// boxes) is refused beyond it; that is not what these codes are for.
inline constexpr int kMaxActorCodeUnits = 16384;

class ActorCode {
 public:
  virtual ~ActorCode() = default;
  virtual int dim() const = 0;  // inputs the actor gets
  // The code of obs into out (size dim()). Allocates nothing; std::invalid_argument on a wrong
  // size or a non-finite input.
  virtual void encode(std::span<const double> obs, std::span<double> out) const = 0;
};

}  // namespace cac::core
