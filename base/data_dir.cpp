// The data directory: the environment, then next to the object holding this code, then the
// source tree.
#include "base/data_dir.h"

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "base/error.h"

#ifndef CAC_SOURCE_DIR
#define CAC_SOURCE_DIR ""
#endif

namespace cac {

namespace {

namespace fs = std::filesystem;

bool holds_presets(const fs::path& dir) {
  std::error_code ec;
  return !dir.empty() && fs::is_directory(dir / "presets", ec);
}

// The file of the executable or shared object this function was linked into.
fs::path own_object_dir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&own_object_dir), &info) == 0 ||
      info.dli_fname == nullptr) {
    return {};
  }
  std::error_code ec;
  const fs::path file = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path{} : file.parent_path();
}

}  // namespace

fs::path data_dir() {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("CAC_DATA_DIR"); env != nullptr && *env != '\0') {
    if (holds_presets(env)) return env;
    throw RuntimeFailure(std::string("CAC_DATA_DIR=") + env + ": no presets/ folder there");
  }
  const fs::path own = own_object_dir();
  if (!own.empty()) {
    tried = {own.parent_path() / "share" / "cac", own / "data"};
  }
  tried.emplace_back(CAC_SOURCE_DIR);
  for (const auto& dir : tried) {
    if (holds_presets(dir)) return dir;
  }
  std::string where;
  for (const auto& dir : tried) where += (where.empty() ? "" : ", ") + dir.string();
  throw RuntimeFailure("no presets/ folder found (looked in " + where +
                       "; set CAC_DATA_DIR to the folder that holds presets/)");
}

}  // namespace cac
