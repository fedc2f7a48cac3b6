// The registered actor codes, in the order of --help and messages: one line each, naming the
// part function its .cpp defines (so no registration depends on static initialisation).
#include "cac/core/codes/registry.h"

#include <string>

#include "cac/base/error.h"
#include "cac/base/params.h"

namespace cac::core {

#define CAC_ACTOR_CODES(CODE) \
  CODE(none_code_part) \
  CODE(rbf_code_part) \
  CODE(rbf_odd_code_part) \
  CODE(prefix_code_part) \
  // (end of the list: a new actor code is one line above, ending in a backslash)

CAC_DECLARE_PARTS(ActorCodePart, CAC_ACTOR_CODES)

const PartList<ActorCodePart>& actor_code_parts() {
  static const PartList<ActorCodePart> kParts =
      CAC_PART_LIST(ActorCodePart, "actor code", CAC_ACTOR_CODES);
  return kParts;
}

std::unique_ptr<ActorCode> make_actor_code(const Choice& code, int obs_dim) {
  const std::string prefix = "actor_code.";
  code.params().validate(prefix);
  try {
    return actor_code_parts().of(code).make(code.params(), obs_dim);
  } catch (const UsageError& e) {
    throw UsageError(prefix + e.what());
  }
}

// The paper: the actor reads the observation itself.
ActorCodePart none_code_part() {
  return {"none", "the actor reads the observation itself (the paper)",
          [] { return make_params_box<NoParams>(); },
          [](const ParamsBox&, int) -> std::unique_ptr<ActorCode> { return nullptr; }};
}

}  // namespace cac::core
