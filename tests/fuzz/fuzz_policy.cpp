// Fuzz target: the policy loader (core/agent.h agent_from_json after the strict JSON parse that
// load_agent does). A loaded agent must also act on a zero observation without failing.
#include <vector>

#include "cac/base/json_input.h"
#include "cac/core/agent.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cac::fuzz::run_refusing([&] {
    const nlohmann::json j = cac::parse_json_input(cac::fuzz::text_of(data, size));
    std::unique_ptr<cac::core::Agent> agent;
    try {
      agent = cac::core::agent_from_json(j);
    } catch (const nlohmann::json::exception&) {
      return;  // load_agent's "malformed agent file" (exit 2)
    }
    agent->set_exploration(false);
    const std::vector<double> obs(static_cast<std::size_t>(agent->observation_dim()), 0.0);
    std::vector<double> action(static_cast<std::size_t>(agent->action_dim()), 0.0);
    agent->begin_episode();
    agent->act(obs, 0.0, action);
  });
}
