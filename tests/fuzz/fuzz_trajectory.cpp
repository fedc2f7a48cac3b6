// Fuzz target: the trajectory CSV parser of `cac render --trajectory`.
#include <cmath>
#include <cstdlib>

#include "cac/render/trajectory_csv.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cac::fuzz::run_refusing([&] {
    const auto frames =
        cac::render::parse_trajectory_csv(std::string(cac::fuzz::text_of(data, size)), "t.csv");
    for (std::size_t i = 1; i < frames.size(); ++i) {
      if (!(frames[i].t > frames[i - 1].t)) std::abort();  // time must increase
    }
  });
}
