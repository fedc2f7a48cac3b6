// Fuzz target: a user's preset file (`--algo my.json`). The input is the file; it is read,
// merged over what it extends and resolved on every shipped task, as `cac train --algo FILE`
// would, and the resolved configuration goes through the up-front trial checks.
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "tasks/cartpole/trial_limits.h"
#include "tasks/presets/preset_store.h"
#include "tasks/presets/run_resolver.h"
#include "tests/fuzz/fuzz_target.h"

namespace {
constexpr double kPaperDt = 0.01;  // [s]
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One file per process, rewritten for every input: a preset is read by path.
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("cac_fuzz_preset_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data),  // NOLINT: bytes viewed as chars
              static_cast<std::streamsize>(size));
  }
  const cac::tasks::PresetStore& store = cac::tasks::PresetStore::shipped();
  for (const auto& task : store.task_names()) {
    cac::fuzz::run_refusing([&] {
      const cac::tasks::LearnerRun run =
          cac::tasks::resolve_learner(store, file.string(), task, std::nullopt);
      cac::tasks::check_trial(run.cfg, kPaperDt, "--dt");
    });
  }
  return 0;
}
