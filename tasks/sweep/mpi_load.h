// Finds and loads the MPI plugin libcac_mpi.so (mpi_transport.h) for a sweep under mpirun or
// srun: `cac` itself links no MPI library, so a machine without Open MPI runs every other
// command (docs/sweep.md, "Clusters").
#pragma once

#include <filesystem>

#include "cac/tasks/sweep/mpi_transport.h"

namespace cac::tasks::mpi {

// Where the plugin of this executable is: ../lib/cac/libcac_mpi.so from the folder of the
// running binary (/proc/self/exe), the same in the build tree (build/apps/cac,
// build/lib/cac/) and installed (bin/cac, lib/cac/). Never the working directory, a search
// path or an environment variable: those come from whoever starts the job.
std::filesystem::path plugin_path();

// The plugin's table, loaded once (RTLD_NOW | RTLD_LOCAL) and kept for the process. Throws
// RuntimeFailure in one line naming the plugin and how to get it when it is missing, cannot
// load (no Open MPI) or is of another version.
const CacMpiTransport& load_transport();

}  // namespace cac::tasks::mpi
