// The plan of a sweep from its flags, the stored sweep.json and the defaults (see
// sweep_request.h).
#include "cac/tasks/sweep/sweep_request.h"

#include <limits>

#include "cac/base/json_input.h"
#include "cac/tasks/sweep/sweep_files.h"

namespace cac::tasks {

namespace {

// The flag's value if given, else the stored key's (read checked, `bounds` an integer's
// range), else `fallback()`.
template <class T, class Fallback, class... Bounds>
T pick(const std::optional<T>& flag, const std::optional<nlohmann::json>& stored,
       const std::string& json_path, const char* key, Fallback fallback, Bounds... bounds) {
  if (flag) return *flag;
  if (stored) {
    if (const auto it = stored->find(key); it != stored->end()) {
      return json_to<T>(*it, json_path + ": key " + key, bounds...);
    }
  }
  return fallback();
}

}  // namespace

std::optional<nlohmann::json> read_stored_plan(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kSweepJson;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return read_json_object(path, "a sweep configuration");
}

SweepPlan request_plan(const PlanRequest& q, const PlanDefaults& defaults,
                       const std::optional<nlohmann::json>& stored,
                       const std::filesystem::path& dir) {
  const std::string json_path = (dir / kSweepJson).string();
  const bool stored_task = !q.task && stored && stored->contains("task");
  SweepPlan plan;
  plan.algos = pick(q.algos, stored, json_path, "algos", [&] { return defaults.algos; });
  plan.task = pick(q.task, stored, json_path, "task", [&] { return defaults.task(plan.algos); });
  const std::vector<double> task_dts =
      defaults.dts(plan.task, stored_task ? json_path + ": key task" : std::string("--task"));
  // A copy: task_dts is read again below (a captured reference is never moved from).
  plan.dts = pick(q.dts, stored, json_path, "dts",
                  [&] { return task_dts; });  // NOLINT(performance-no-automatic-move)
  if (q.dts && q.dts->empty()) plan.dts = task_dts;
  if (q.tuned_for || (stored && stored->contains("tuned_for"))) {
    plan.tuned_for =
        pick(q.tuned_for, stored, json_path, "tuned_for", [] { return std::string(); });
  }
  // A count read from the file must be one already: validate() names the flag.
  constexpr int kMaxCount = std::numeric_limits<int>::max();
  plan.trials = pick(
      q.trials, stored, json_path, "trials", [&] { return defaults.trials; }, 1, kMaxCount);
  plan.seed = pick(q.seed, stored, json_path, "seed", [&] { return defaults.seed; });
  plan.max_epochs = pick(
      q.max_epochs, stored, json_path, "max_epochs", [&] { return defaults.max_epochs; }, 1,
      kMaxCount);
  plan.sets = pick(q.sets, stored, json_path, "sets", [] { return std::vector<std::string>(); });
  plan.validate();
  return plan;
}

}  // namespace cac::tasks
