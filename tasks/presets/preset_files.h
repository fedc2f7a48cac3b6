// One preset or task file of presets/ (presets/README.md has the format) read and checked on
// its own: its keys and their types, its values on a throwaway configuration. The store
// (preset_store.h) resolves the files together. Every refusal is a UsageError naming the file
// and the key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cac/tasks/presets/preset_store.h"

namespace cac::tasks {

// A task file (presets/tasks/NAME.json), its name that of the file, its default dt and dts in
// the range every trial accepts, its `set` of task.* keys only and each key's value checked.
TaskDef read_task_file(const std::filesystem::path& file);

// A learner or alias file as JSON, its keys and those of its task sections checked.
nlohmann::json read_learner_file(const std::filesystem::path& file);
// The same checks of a file already read (`where` names it).
void check_learner(const nlohmann::json& j, const std::string& where);

// The string at `key` ("" if absent and not `required`), refused if it is not a string.
std::string string_key(const nlohmann::json& j, const char* key, const std::string& where,
                       bool required);
// The object at `key` (an empty one if absent), refused if it is not an object.
const nlohmann::json& object_key(const nlohmann::json& j, const char* key,
                                 const std::string& where);

// The regular *.json files of `dir`, sorted (so that the first bad one is the same everywhere).
std::vector<std::filesystem::path> json_files(const std::filesystem::path& dir);

}  // namespace cac::tasks
