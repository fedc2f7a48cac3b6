// Trial seeds of the sweep: derive_seed over a sweep-only domain tag.
#include "cac/tasks/sweep/sweep_seeds.h"

#include <bit>

#include "cac/base/rng.h"

namespace cac::tasks {

namespace {
// Tags separating the seed derivation of sweep trials from any other use of derive_seed.
constexpr std::uint64_t kSweepSeedDomain = 0x5357454550ULL;  // "SWEEP"
// Trial seeds keep 63 bits so that every reader of signed 64-bit integers takes them as they
// are: `cac train --seed`, pandas' int64 columns.
constexpr std::uint64_t kSeedMask = 0x7FFFFFFFFFFFFFFFULL;
}  // namespace

std::uint64_t trial_seed(std::uint64_t seed, std::string_view algo, double dt, int trial) {
  const std::uint64_t s =
      derive_seed(seed, {kSweepSeedDomain, hash_tag(algo), std::bit_cast<std::uint64_t>(dt),
                         static_cast<std::uint64_t>(trial)});
  return s & kSeedMask;
}

}  // namespace cac::tasks
