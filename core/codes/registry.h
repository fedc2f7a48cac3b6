// The registered actor codes (core/actor_code.h): one entry each in core/codes/registry.cpp.
#pragma once

#include <memory>
#include <string_view>

#include "cac/base/part_list.h"
#include "cac/core/actor_code.h"

namespace cac::core {

struct ActorCodePart {
  std::string_view name;     // the value of agent.actor_code.kind
  std::string_view summary;  // one line for --help and docs
  std::unique_ptr<ParamsBox> (*params)();
  // The code for an observation of obs_dim values, or nullptr: the actor reads the
  // observation. `params` is the part's own (validated by the caller). Throws UsageError
  // naming the key relative to the code ("inputs: ...").
  std::unique_ptr<ActorCode> (*make)(const ParamsBox& params, int obs_dim);
};

const PartList<ActorCodePart>& actor_code_parts();

// The code a choice of actor_code_parts() holds (validated here), or nullptr for none. Throws
// UsageError "actor_code.KEY: ...".
std::unique_ptr<ActorCode> make_actor_code(const Choice& code, int obs_dim);

}  // namespace cac::core
