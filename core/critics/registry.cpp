// The registered critics, in the order of --help and messages: one line each, naming the part
// function its .cpp defines (so no registration depends on static initialisation).
#include "cac/core/critics/registry.h"

namespace cac::core {

#define CAC_CRITICS(CRITIC) \
  CRITIC(cascade_critic_part) \
  CRITIC(coded_critic_part) \
  CRITIC(linear_critic_part) \
  CRITIC(null_critic_part) \
  CRITIC(td_lambda_critic_part) \
  // (end of the list: a new critic is one line above, ending in a backslash)

CAC_DECLARE_PARTS(CriticPart, CAC_CRITICS)

const PartList<CriticPart>& critic_parts() {
  static const PartList<CriticPart> kParts = CAC_PART_LIST(CriticPart, "critic", CAC_CRITICS);
  return kParts;
}

std::unique_ptr<Critic> make_critic(const Choice& critic, const CriticSetup& setup, Rng& rng) {
  critic.params().validate("");
  return critic_parts().of(critic).make(critic.params(), setup, rng);
}

}  // namespace cac::core
