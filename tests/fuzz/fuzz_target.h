// What every fuzz target shares: the libFuzzer entry point's signature, and the rule that an
// input may be refused only with the suite's own errors (UsageError, RuntimeFailure); anything
// else escaping, a crash or a sanitizer report is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cac/base/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace cac::fuzz {

// The input as text.
inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};  // NOLINT: bytes viewed as chars
}

// Runs `body`; the suite's own refusals are expected answers, everything else propagates.
template <class F>
int run_refusing(F&& body) {
  try {
    body();
  } catch (const UsageError&) {
  } catch (const RuntimeFailure&) {
  }
  return 0;
}

}  // namespace cac::fuzz
