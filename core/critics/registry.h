// The registered critics (core/critic.h): one entry each in core/critics/registry.cpp.
#pragma once

#include <memory>
#include <string_view>

#include "cac/base/part_list.h"
#include "cac/base/rng.h"
#include "cac/core/critic.h"

namespace cac::core {

struct CriticPart {
  std::string_view name;     // the value of agent.critic.kind and of `cac cues --critic`
  std::string_view summary;  // one line for --help and docs
  std::unique_ptr<ParamsBox> (*params)();
  // A critic of the part's own params (validated by the caller) for `setup`; initial weights
  // from rng. Throws UsageError naming the key relative to the critic ("ridge: ...").
  std::unique_ptr<Critic> (*make)(const ParamsBox& params, const CriticSetup& setup, Rng& rng);
};

const PartList<CriticPart>& critic_parts();

// The critic a choice of critic_parts() holds, validated. Throws UsageError "KEY: ...", the key
// relative to the critic.
std::unique_ptr<Critic> make_critic(const Choice& critic, const CriticSetup& setup, Rng& rng);

}  // namespace cac::core
