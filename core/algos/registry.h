// The registered learning algorithms (agent.algo): one entry each in core/algos/registry.cpp.
// An algorithm is an actor signal for the actor-critic agent (cac: a critic's TD error; pg: the
// reward minus a baseline) or an agent of its own (asace).
#pragma once

#include <memory>
#include <string_view>

#include "cac/base/part_list.h"
#include "cac/core/agent.h"

namespace cac::core {

struct AlgorithmPart {
  std::string_view name;     // the value of agent.algo
  std::string_view summary;  // one line for --help and docs
  std::unique_ptr<ParamsBox> (*params)();
  // The agent of cfg (validated, its algo this part) for `shape`. Throws UsageError naming the
  // key relative to the agent ("critic.ridge: ...").
  std::unique_ptr<Agent> (*make)(const AgentConfig& cfg, const AgentShape& shape);
};

const PartList<AlgorithmPart>& algorithm_parts();

}  // namespace cac::core
