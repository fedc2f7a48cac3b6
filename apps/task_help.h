// --help texts that list what the preset folder holds (the tasks and their defaults), filled
// when help is printed: the lists never go stale, and no command reads the preset folder before
// it runs (a broken CAC_DATA_DIR is then the command's error, not every --help's).
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "cac/tasks/presets/preset_store.h"

namespace cac::app {

// Gives `opt` the description `text()` when help is printed (`before` + "(`cac presets` lists
// them)" until then, and if the preset folder cannot be read).
void describe_on_help(CLI::Option* opt, const std::string& before,
                      std::function<std::string()> text);
// Fills every description given to describe_on_help; main() calls it before printing help.
void describe_for_help();

// "paper2014 | bsa1983 | ...": the shipped tasks in the store's order.
std::string task_choices();
// "paper2014: X, bsa1983: Y, ...": each shipped task with fn(task).
std::string per_task(const std::function<std::string(const tasks::TaskDef&)>& fn);

}  // namespace cac::app
