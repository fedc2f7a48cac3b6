// The run-time data folder: found from the path of the loaded image (dladdr), so an install
// into any prefix works without configuration, with the source tree as the build tree's answer.
#include "cac/base/data_dir.h"

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <system_error>

#include "cac/base/error.h"

#ifndef CAC_SOURCE_DIR
#error "CAC_SOURCE_DIR must name the source tree (base/CMakeLists.txt defines it)"
#endif

namespace cac {

namespace fs = std::filesystem;

namespace {

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// The file this function's code was loaded from: the executable, or the Python extension
// module when the library is linked into one. /proc/self/exe is the answer for the executable
// (dladdr may give it as typed on the command line); empty when neither can be read.
fs::path loaded_image() {
  Dl_info info{};
  std::error_code ec;
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): dladdr takes a code address.
  const void* self = reinterpret_cast<const void*>(&loaded_image);
  if (dladdr(self, &info) != 0 && info.dli_fname != nullptr && info.dli_fname[0] == '/') {
    fs::path p = fs::canonical(info.dli_fname, ec);
    if (!ec) return p;
  }
  fs::path exe = fs::canonical("/proc/self/exe", ec);
  return ec ? fs::path{} : exe;
}

}  // namespace

fs::path find_data_dir(const fs::path& image, const fs::path& source_dir) {
  if (!image.empty()) {
    fs::path dir = image.parent_path();
    for (int level = 0; level < kDataDirSearchDepth && dir.has_relative_path(); ++level) {
      dir = dir.parent_path();
      fs::path candidate = dir / "share" / "cac";
      if (is_dir(candidate)) return candidate;
    }
  }
  if (!source_dir.empty() && is_dir(source_dir)) return source_dir;
  throw RuntimeFailure("data folder not found: no share/cac within " +
                       std::to_string(kDataDirSearchDepth) + " levels above '" +
                       image.parent_path().string() + "' and no source tree at '" +
                       source_dir.string() + "' (reinstall cac, or run it from its build tree)");
}

fs::path data_dir() {
  // An explicit folder (a copy of the presets under test, an unusual install) wins.
  // It is the user's setting, so a bad one is bad input (exit 2) named as the variable.
  if (const char* env = std::getenv("CAC_DATA_DIR"); env != nullptr && *env != '\0') {
    fs::path dir(env);
    std::error_code ec;
    const std::string var = std::string("CAC_DATA_DIR=") + env;
    if (!fs::exists(dir, ec)) throw UsageError(var + ": no such folder");
    if (!is_dir(dir)) throw UsageError(var + ": not a folder");
    for (const char* sub : {"presets", "presets/tasks"}) {
      if (!is_dir(dir / sub)) throw UsageError(var + ": no " + sub + "/ folder there");
    }
    return dir;
  }
  return find_data_dir(loaded_image(), CAC_SOURCE_DIR);
}

}  // namespace cac
