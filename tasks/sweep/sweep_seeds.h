// The seed of each sweep trial, a function of (root seed, algo, dt, trial) only: never of the
// plan's other cells, the schedule or the thread count, so a sweep can grow and be resumed.
#pragma once

#include <cstdint>
#include <string_view>

namespace cac::tasks {

// A trial's seed. dt enters through its exact binary value, so "0.010" and "0.01" name the
// same trial. The seed is below 2^63 (fits a signed 64-bit int).
std::uint64_t trial_seed(std::uint64_t seed, std::string_view algo, double dt, int trial);

// How trial_seed derives, as sweep.json records it.
inline constexpr const char* kTrialSeedDerivation =
    "derive_seed(seed, {SWEEP, hash_tag(algo), bits(dt), trial}), trial 0-based (core/rng.h)";

}  // namespace cac::tasks
