// The sweep plan's checks and JSON form, and its units of work in canonical and schedule order.
#include "cac/tasks/sweep/sweep_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "cac/base/error.h"
#include "cac/base/json_input.h"
#include "cac/base/number.h"
#include "cac/tasks/cartpole/trial_limits.h"
#include "cac/tasks/sweep/sweep_seeds.h"

namespace cac::tasks {

void SweepPlan::validate() const {
  if (algos.empty()) throw UsageError("--algos: no algorithm given");
  std::set<std::string> seen_algos;
  for (const auto& a : algos) {
    if (!seen_algos.insert(a).second) throw UsageError("--algos: '" + a + "' given twice");
    if (a.find_first_of(",\"\n") != std::string::npos) {
      throw UsageError("--algos: '" + a + "' is not a valid algorithm name");
    }
  }
  if (dts.empty()) throw UsageError("--dts: no time step given");
  std::set<double> seen_dts;
  for (double dt : dts) {
    if (!std::isfinite(dt) || dt <= 0.0) {
      throw UsageError("--dts: time step must be a positive number of seconds, got '" +
                       format_double(dt) + "'");
    }
    check_dt(dt, "--dts");
    if (!seen_dts.insert(dt).second) {
      throw UsageError("--dts: '" + format_double(dt) + "' given twice");
    }
  }
  if (trials < 1) throw UsageError("--trials: must be >= 1, got " + std::to_string(trials));
  // In double: the product of three counts may not fit.
  const double total = static_cast<double>(algos.size()) * static_cast<double>(dts.size()) *
                       static_cast<double>(trials);
  if (total > static_cast<double>(kMaxSweepTrials)) {
    throw UsageError("--trials: " + std::to_string(trials) + " trials x " +
                     std::to_string(algos.size()) + " algorithms x " + std::to_string(dts.size()) +
                     " time steps exceeds the limit of " + std::to_string(kMaxSweepTrials) +
                     " trials per sweep");
  }
  if (max_epochs < 1) {
    throw UsageError("--max-epochs: must be >= 1, got " + std::to_string(max_epochs));
  }
}

nlohmann::json plan_to_json(const SweepPlan& plan) {
  nlohmann::json j = nlohmann::json::object();
  j["version"] = plan.version;
  j["algos"] = plan.algos;
  j["dts"] = plan.dts;
  j["trials"] = plan.trials;
  j["seed"] = plan.seed;
  j["max_epochs"] = plan.max_epochs;
  j["task"] = plan.task;
  j["sets"] = plan.sets;
  j["configs"] = plan.configs;
  j["presets"] = plan.presets;
  if (plan.tuned_for) j["tuned_for"] = *plan.tuned_for;
  j["seed_derivation"] = kTrialSeedDerivation;
  return j;
}

SweepPlan plan_from_json(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw UsageError(file + ": not a sweep configuration");
  const auto key = [&](const char* name) -> const nlohmann::json& {
    const auto it = j.find(name);
    if (it == j.end()) throw UsageError(file + ": no key " + name);
    return *it;
  };
  const auto where = [&](const char* name) { return file + ": key " + name; };
  SweepPlan plan;
  plan.algos = json_to<std::vector<std::string>>(key("algos"), where("algos"));
  plan.dts = json_to<std::vector<double>>(key("dts"), where("dts"));
  plan.trials = json_to<int>(key("trials"), where("trials"), 1, std::numeric_limits<int>::max());
  plan.seed = json_to<std::uint64_t>(key("seed"), where("seed"));
  plan.max_epochs =
      json_to<int>(key("max_epochs"), where("max_epochs"), 1, std::numeric_limits<int>::max());
  if (j.contains("task")) plan.task = json_to<std::string>(j.at("task"), where("task"));
  plan.sets = json_to<std::vector<std::string>>(key("sets"), where("sets"));
  plan.configs = key("configs");
  if (j.contains("presets")) plan.presets = j.at("presets");
  if (j.contains("tuned_for")) {
    plan.tuned_for = json_to<std::string>(j.at("tuned_for"), where("tuned_for"));
  }
  plan.version = json_to<std::string>(key("version"), where("version"));
  return plan;
}

std::vector<TrialTask> make_tasks(const SweepPlan& plan) {
  std::vector<TrialTask> tasks;
  tasks.reserve(plan.tasks());
  for (std::size_t a = 0; a < plan.algos.size(); ++a) {
    for (std::size_t d = 0; d < plan.dts.size(); ++d) {
      for (int t = 0; t < plan.trials; ++t) {
        TrialTask task;
        task.index = tasks.size();
        task.algo_index = a;
        task.dt_index = d;
        task.trial = t;
        task.algo = plan.algos[a];
        task.dt = plan.dts[d];
        task.seed = trial_seed(plan.seed, task.algo, task.dt, t);
        tasks.push_back(std::move(task));
      }
    }
  }
  return tasks;
}

std::vector<std::size_t> schedule_order(const SweepPlan& plan) {
  const auto tasks = make_tasks(plan);
  std::vector<std::size_t> order(tasks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const TrialTask& a = tasks[i];
    const TrialTask& b = tasks[j];
    if (a.dt != b.dt) return a.dt < b.dt;
    if (a.trial != b.trial) return a.trial < b.trial;
    return a.algo_index < b.algo_index;
  });
  return order;
}

std::optional<std::string> record_inconsistency(const TrialRecord& r, int cap) {
  const auto n = [](long long v) { return std::to_string(v); };
  if (r.success() != r.epochs_to_success.has_value()) {
    return std::string(r.success() ? "a success without epochs_to_success"
                                   : "epochs_to_success for a failed trial");
  }
  if (r.epochs < 1) return "epochs " + n(r.epochs) + ": a trial runs at least one epoch";
  if (r.epochs_to_success && (*r.epochs_to_success < 1 || *r.epochs_to_success > r.epochs)) {
    return "epochs_to_success " + n(*r.epochs_to_success) + " is not in 1..epochs (" + n(r.epochs) +
           ")";
  }
  if (cap > 0 && r.epochs > cap) {
    return "epochs " + n(r.epochs) + " exceeds the sweep's max_epochs " + n(cap);
  }
  // Every finished epoch takes a step; a diverged trial's last epoch has none counted.
  const long long finished = r.diverged() ? r.epochs - 1 : r.epochs;
  if (r.steps < finished) {
    return "steps " + n(r.steps) + " for " + n(finished) + " finished epochs (each takes a step)";
  }
  if (!std::isfinite(r.wall_s) || r.wall_s < 0.0) {
    return "wall_s " + format_double(r.wall_s) + " is not a finite time >= 0";
  }
  return std::nullopt;
}

std::string trial_name(const TrialTask& task) {
  return "trial " + task.algo + " dt=" + format_double(task.dt) + " #" +
         std::to_string(task.trial) + " (seed " + std::to_string(task.seed) + ")";
}

}  // namespace cac::tasks
