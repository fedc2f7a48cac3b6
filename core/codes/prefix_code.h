// The actor code prefix: the observation's first `inputs` values, unchanged; the rest reach the
// critic only (a value code the actor must not read, docs/swingup.md).
#pragma once

#include <span>
#include <string_view>

#include "cac/core/actor_code.h"

namespace cac::core {

struct PrefixCodeParams {
  int inputs = 0;  // how many leading observation values the actor reads [count]

  // Throws cac::UsageError naming prefix + the bad key.
  void validate(std::string_view prefix = "") const;

  template <class V>
  void visit(V& v) {
    v("inputs", inputs, "the actor reads observation values 0..inputs-1, the critic all [1..obs]");
  }
};

class PrefixCode final : public ActorCode {
 public:
  // Throws cac::UsageError "inputs: ..." for a prefix longer than the observation.
  PrefixCode(const PrefixCodeParams& p, int obs_dim);
  int dim() const override { return dim_; }
  void encode(std::span<const double> obs, std::span<double> out) const override;

 private:
  int dim_;
  int obs_dim_;
};

}  // namespace cac::core
