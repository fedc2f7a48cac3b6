// Fuzz target: the trials.csv reader of `cac sweep --resume`, against a fixed small plan.
#include <cstdlib>

#include "tasks/sweep/sweep_files.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

cac::tasks::SweepPlan small_plan() {
  cac::tasks::SweepPlan plan;
  plan.algos = {"cac", "pg"};
  plan.dts = {0.02, 0.01};
  plan.trials = 3;
  plan.seed = 3;
  plan.max_epochs = 5;
  return plan;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const cac::tasks::SweepPlan plan = small_plan();
  return cac::fuzz::run_refusing([&] {
    const cac::tasks::SweepResults r =
        cac::tasks::parse_trials_csv(plan, cac::fuzz::text_of(data, size), "trials.csv");
    if (r.size() != plan.tasks()) std::abort();
    // What was read back must write out again and read back the same.
    const std::string again = cac::tasks::format_trials_csv(plan, r);
    if (cac::tasks::parse_trials_csv(plan, again, "again").size() != r.size()) std::abort();
  });
}
