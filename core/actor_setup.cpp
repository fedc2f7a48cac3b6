// The configured actor: defaults and checks.
#include "cac/core/actor_setup.h"

#include <string>

#include "cac/core/codes/registry.h"

namespace cac::core {

ActorSetup::ActorSetup() : code(actor_code_parts(), "none") {}

void ActorSetup::validate(std::string_view prefix) const {
  actor.validate(std::string(prefix) + "actor.");
  code.params().validate(std::string(prefix) + "actor_code.");
}

}  // namespace cac::core
