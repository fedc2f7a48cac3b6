// The registered critics, in the order of --help and messages: one line each, naming the part
// function its .cpp defines (so no registration depends on static initialisation).
#include "core/critics/registry.h"

namespace cac::core {

#define CAC_CRITICS(CRITIC)   \
  CRITIC(cascade_critic_part) \
  CRITIC(linear_critic_part)  \
  CRITIC(null_critic_part)    \
  CRITIC(td_lambda_critic_part)

#define CAC_DECLARE(part) CriticPart part();
CAC_CRITICS(CAC_DECLARE)
#undef CAC_DECLARE

const PartList<CriticPart>& critic_parts() {
#define CAC_ENTRY(part) part(),
  static const PartList<CriticPart> list("critic", {CAC_CRITICS(CAC_ENTRY)});
#undef CAC_ENTRY
  return list;
}

std::unique_ptr<Critic> make_critic(const Choice& critic, const CriticSetup& setup, Rng& rng) {
  critic.params().validate("");
  return critic_parts().of(critic).make(critic.params(), setup, rng);
}

}  // namespace cac::core
