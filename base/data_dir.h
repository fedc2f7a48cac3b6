// Where the suite's run-time data (the presets/ folder) lives: an installed share/cac beside the
// binary or module that holds this code, else the source tree the build came from.
#pragma once

#include <filesystem>

namespace cac {

// Ancestors of an installed image's folder searched for share/cac: <prefix>/bin/cac is one
// level below the prefix, <prefix>/lib/python3/dist-packages/cac/_cac.so four.
inline constexpr int kDataDirSearchDepth = 4;

// The data folder for the program or shared object at `image`: the nearest
// <ancestor>/share/cac of image's folder (at most kDataDirSearchDepth levels up), else
// `source_dir` if it is a folder. Throws RuntimeFailure naming both places when neither exists.
std::filesystem::path find_data_dir(const std::filesystem::path& image,
                                    const std::filesystem::path& source_dir);

// $CAC_DATA_DIR if set, else find_data_dir for the image (executable or Python extension) this
// library is linked into and the source tree of this build. Throws UsageError "CAC_DATA_DIR=DIR:
// ..." for a variable that names no folder, or one without presets/ and presets/tasks/;
// RuntimeFailure as find_data_dir.
std::filesystem::path data_dir();

}  // namespace cac
