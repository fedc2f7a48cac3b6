// Where the suite's run-time data (the preset files) lives: beside an installed binary or
// module (<prefix>/share/cac), else the source tree the build came from.
#pragma once

#include <filesystem>

namespace cac {

// The data directory, holding presets/: $CAC_DATA_DIR if set; else <dir>/../share/cac or
// <dir>/data of the binary or shared object holding this code (an install, a Python package);
// else the source tree (compiled in). Throws RuntimeFailure naming the places looked at if none
// holds presets/.
std::filesystem::path data_dir();

}  // namespace cac
