// The registered algorithms, in the order of --help and messages: one line each, naming the
// part function its .cpp defines (so no registration depends on static initialisation).
#include "core/algos/registry.h"

namespace cac::core {

#define CAC_ALGORITHMS(ALGO) \
  ALGO(cac_algorithm_part)   \
  ALGO(pg_algorithm_part)    \
  ALGO(asace_algorithm_part)

#define CAC_DECLARE(part) AlgorithmPart part();
CAC_ALGORITHMS(CAC_DECLARE)
#undef CAC_DECLARE

const PartList<AlgorithmPart>& algorithm_parts() {
#define CAC_ENTRY(part) part(),
  static const PartList<AlgorithmPart> list("algorithm", {CAC_ALGORITHMS(CAC_ENTRY)});
#undef CAC_ENTRY
  return list;
}

}  // namespace cac::core
