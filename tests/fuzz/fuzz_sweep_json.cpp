// Fuzz target: the sweep.json reader of `cac sweep --resume`: the strict JSON parse, the plan
// read from it and checked, and the comparison against the plan it stores.
#include "cac/base/json_input.h"
#include "cac/tasks/sweep/sweep_plan.h"
#include "cac/tasks/sweep/sweep_resume.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cac::fuzz::run_refusing([&] {
    const nlohmann::json j = cac::parse_json_input(cac::fuzz::text_of(data, size));
    // Every refusal is a UsageError naming the key; a nlohmann exception escaping is a bug.
    const cac::tasks::SweepPlan plan = cac::tasks::plan_from_json(j, "sweep.json");
    plan.validate();
    (void)cac::tasks::first_difference(j, cac::tasks::plan_to_json(plan));
    (void)cac::tasks::make_tasks(plan);
  });
}
