// Fuzz target: the force-file parser of `cac replay` (one finite number per line).
#include <cmath>
#include <cstdlib>

#include "cac/base/number.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cac::fuzz::run_refusing([&] {
    for (const double v : cac::parse_number_lines("--forces f", cac::fuzz::text_of(data, size))) {
      if (!std::isfinite(v)) std::abort();  // the parser promises finite numbers only
    }
  });
}
