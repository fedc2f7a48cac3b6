// Named task presets (`--task`): the protocol a trial runs under, applied to an algorithm's
// preset before --config and --set. One entry per task in task_presets.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tasks/cartpole_trial.h"

namespace cac::tasks {

struct TaskPreset {
  std::string_view name;
  std::string_view summary;      // one line for --help
  double default_dt = 0.01;      // [s] of `cac train` without --dt
  std::string_view default_dts;  // of `cac sweep` without --dts, comma-separated [s]
  // Sets the task's fields (and any algorithm-specific adjustment on this task) in cfg, which
  // holds the algorithm's preset.
  void (*apply)(TrainConfig& cfg) = nullptr;
  // The algorithm preset of `cac train` without --algo: where it was measured, the one without
  // the slow mode (docs/results.md §5), else the paper's cac.
  std::string_view default_algo = "cac";
};

inline constexpr std::string_view kDefaultTask = "paper2014";

// The rules of `--task long` (issue 11, E2): the cart observed, a fixed +-2.4 m track, 60 s
// balances. The long-horizon algorithm presets (`cac-ct-long`, ...) apply them too.
void long_horizon_task(CartPoleTaskParams& t);

// Throws UsageError "--task: unknown task 'NAME' (paper2014 | bsa1983 | swingup | long)".
const TaskPreset& task_preset(std::string_view name);
std::vector<std::string> task_preset_names();
// "paper2014 | bsa1983" for messages and --help.
std::string task_preset_list(std::string_view separator);

// The algorithm's preset with the task's preset applied (what --config and --set start from).
TrainConfig preset(std::string_view algo, std::string_view task);

}  // namespace cac::tasks
