// The agent's configuration: the checks of the chosen algorithm (its default is set where the
// algorithms are registered, core/algos/registry.cpp).
#include "cac/core/agent_config.h"

namespace cac::core {

void AgentConfig::validate(std::string_view prefix) const { algo.params().validate(prefix); }

}  // namespace cac::core
