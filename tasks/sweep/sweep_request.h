// A sweep's plan from what its caller asked for and, on a resumed sweep, from the sweep.json
// stored in DIR: a flag given wins (open_sweep then refuses one that differs from the stored
// sweep), a flag left out takes the stored value, so `cac sweep --out DIR --resume` continues
// whatever DIR holds, and else its default.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/tasks/sweep/sweep_plan.h"

namespace cac::tasks {

// The flags as given; nullopt = not given.
struct PlanRequest {
  std::optional<std::vector<std::string>> algos;
  std::optional<std::string> task;
  std::optional<std::string> tuned_for;
  std::optional<std::vector<double>> dts;  // given empty: the task's default time steps
  std::optional<int> trials;
  std::optional<std::uint64_t> seed;
  std::optional<int> max_epochs;
  std::optional<std::vector<std::string>> sets;
};

// What a flag neither given nor stored takes. The sweep knows no presets: the caller's
// functions say what the algorithms' own task is and which time steps a task has by default.
struct PlanDefaults {
  std::vector<std::string> algos;
  int trials = 20;
  std::uint64_t seed = 1;
  int max_epochs = 40000;
  std::function<std::string(const std::vector<std::string>& algos)> task;
  // Called for the plan's task whatever gives the time steps, so that an unknown task is
  // refused naming `where` (the flag, or the stored file and key).
  std::function<std::vector<double>(const std::string& task, const std::string& where)> dts;
};

// DIR/sweep.json as an object (read_json_object), or nullopt if DIR holds none.
std::optional<nlohmann::json> read_stored_plan(const std::filesystem::path& dir);

// The plan, validated, with its `version` left empty. A stored value is read through the
// checked reader (json_to), its refusal naming the file and key; trials and max_epochs must be
// >= 1 there as on the command line.
SweepPlan request_plan(const PlanRequest& request, const PlanDefaults& defaults,
                       const std::optional<nlohmann::json>& stored,
                       const std::filesystem::path& dir);

}  // namespace cac::tasks
