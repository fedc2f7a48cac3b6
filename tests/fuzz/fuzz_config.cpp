// Fuzz target: the configuration parser with --set. The first line is a JSON configuration
// (train --config's parameter tree), every further line a --set KEY=VALUE; the result goes
// through the up-front trial checks at the paper's dt, as `cac train` does.
#include <string>

#include "cac/base/json_input.h"
#include "cac/base/number.h"
#include "cac/base/params.h"
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/presets/run_resolver.h"
#include "fuzz_target.h"

namespace {
constexpr double kPaperDt = 0.01;  // [s]
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cac::fuzz::run_refusing([&] {
    const std::string_view text = cac::fuzz::text_of(data, size);
    const std::size_t nl = text.find('\n');
    cac::tasks::TrainConfig cfg = cac::tasks::preset("cac");
    const nlohmann::json j = cac::parse_json_input(text.substr(0, nl));
    cac::params_from_json(cfg, j);
    if (nl != std::string_view::npos) {
      for (const std::string_view line : cac::split(text.substr(nl + 1), '\n')) {
        cac::apply_setting(cfg, line);
      }
    }
    cac::tasks::check_trial(cfg, kPaperDt, "--dt");
  });
}
