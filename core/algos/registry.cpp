// The registered algorithms, in the order of --help and messages: one line each, naming the
// part function its .cpp defines (so no registration depends on static initialisation); and
// what is built from them: the default configuration and the agent factory.
#include "cac/core/algos/registry.h"

#include <string>

#include "cac/base/error.h"
#include "cac/core/actor_params.h"

namespace cac::core {

#define CAC_ALGORITHMS(ALGO) \
  ALGO(cac_algorithm_part) \
  ALGO(pg_algorithm_part) \
  ALGO(asace_algorithm_part) \
  // (end of the list: a new algorithm is one line above, ending in a backslash)

CAC_DECLARE_PARTS(AlgorithmPart, CAC_ALGORITHMS)

const PartList<AlgorithmPart>& algorithm_parts() {
  static const PartList<AlgorithmPart> kParts =
      CAC_PART_LIST(AlgorithmPart, "algorithm", CAC_ALGORITHMS);
  return kParts;
}

AgentConfig::AgentConfig() : algo(algorithm_parts(), "cac") {}

std::unique_ptr<Agent> make_agent(const AgentConfig& cfg, double dt, int obs_dim, int action_dim,
                                  std::uint64_t seed) {
  cfg.validate();
  check_control_period(dt);
  if (obs_dim < 1)
    throw UsageError("agent: observation dimension must be >= 1, got " + std::to_string(obs_dim));
  if (action_dim < 1)
    throw UsageError("agent: action dimension must be >= 1, got " + std::to_string(action_dim));
  return algorithm_parts().of(cfg.algo).make(cfg, AgentShape{dt, obs_dim, action_dim, seed});
}

}  // namespace cac::core
