// The agent's configuration: the default algorithm and the checks of the chosen one.
#include "core/agent_config.h"

#include "core/algos/registry.h"

namespace cac::core {

AgentConfig::AgentConfig() : algo(algorithm_parts(), "cac") {}

void AgentConfig::validate(std::string_view prefix) const { algo.params().validate(prefix); }

}  // namespace cac::core
