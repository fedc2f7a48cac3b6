# cac_sweep: a sweep runs any trial function over algorithms x time steps x trials. What it
# knows of the cart-pole, and why: the trial outcome (success, stuck, diverged) and the range of
# dt a trial accepts (cartpole/trial_outcome.h, trial_limits.h), and the defaults of the cart-pole
# configuration, with which it reads a sweep.json written before a key existed
# (sweep_resume.cpp). Nothing else: the trials themselves come from the caller.
add_library(cac_sweep
  sweep.cpp
  sweep_files.cpp
  sweep_journal.cpp
  sweep_lock.cpp
  sweep_plan.cpp
  sweep_report.cpp
  sweep_request.cpp
  sweep_resume.cpp
  sweep_seeds.cpp
  sweep_stats.cpp
  sweep_summarize.cpp
)
target_include_directories(cac_sweep PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>)
target_link_libraries(cac_sweep PUBLIC cac_base cac_cartpole PRIVATE Threads::Threads $<BUILD_INTERFACE:cac_warnings>)

# The sweep over MPI ranks, a target of its own so that the build without MPI is unchanged. It
# links no MPI library: its MPI calls are those of the plugin libcac_mpi.so (mpi_transport.h),
# loaded only under mpirun or srun from ../lib/cac/ beside the binary (mpi_load.h), so `cac`
# runs where Open MPI is not installed. The plugin is the only code that includes mpi.h.
if(CAC_WITH_MPI)
  add_library(cac_sweep_mpi sweep_mpi.cpp sweep_mpi_serve.cpp sweep_mpi_wire.cpp mpi_load.cpp)
  target_link_libraries(cac_sweep_mpi PUBLIC cac_sweep PRIVATE ${CMAKE_DL_LIBS} Threads::Threads $<BUILD_INTERFACE:cac_warnings>)
  add_library(cac_mpi MODULE mpi_plugin.cpp)
  target_include_directories(cac_mpi PRIVATE ${CAC_INCLUDE_DIR})
  target_link_libraries(cac_mpi PRIVATE MPI::MPI_CXX cac_warnings)
  # Only the entry point is exported. In the build tree the plugin sits where the installed one
  # does relative to the binary (build/apps/cac -> build/lib/cac/, bin/cac -> lib/cac/).
  set_target_properties(cac_mpi PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/cac)
endif()
