// Fuzz target: the trials.csv readers: `cac sweep --resume`'s, against a fixed small plan, and
// `cac summarize`'s, without one.
#include <cstdlib>
#include <string>

#include "cac/tasks/sweep/sweep_files.h"
#include "fuzz_target.h"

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
  const std::string text(cac::fuzz::text_of(data, size));
  cac::fuzz::run_refusing([&] {
    const cac::tasks::SweepResults r = cac::tasks::parse_trials_csv(plan, text, "trials.csv");
    if (r.size() != plan.tasks()) std::abort();
    // What was read back must write out again and read back the same.
    const std::string again = cac::tasks::format_trials_csv(plan, r);
    if (cac::tasks::parse_trials_csv(plan, again, "again").size() != r.size()) std::abort();
    // A file the strict reader accepts, the plan-free reader accepts too, row for row.
    std::size_t finished = 0;
    for (const auto& t : r) finished += t ? 1 : 0;
    if (cac::tasks::parse_stored_trials(text, "trials.csv").size() != finished) std::abort();
  });
  return cac::fuzz::run_refusing([&] {
    const auto rows = cac::tasks::parse_stored_trials(text, "trials.csv");
    // A row it takes is consistent: epochs to success iff a success, a positive dt.
    for (const auto& row : rows) {
      if (row.record.success() != row.record.epochs_to_success.has_value()) std::abort();
      if (!(row.dt > 0.0)) std::abort();
    }
  });
}
