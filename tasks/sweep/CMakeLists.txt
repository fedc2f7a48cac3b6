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
target_include_directories(cac_sweep PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cac_sweep PUBLIC cac_base cac_cartpole PRIVATE Threads::Threads $<BUILD_INTERFACE:cac_warnings>)

# The sweep's MPI transport, a target of its own so that the build without MPI is unchanged.
if(CAC_WITH_MPI)
  add_library(cac_sweep_mpi sweep_mpi.cpp)
  target_link_libraries(cac_sweep_mpi PUBLIC cac_sweep PRIVATE MPI::MPI_CXX Threads::Threads $<BUILD_INTERFACE:cac_warnings>)
endif()
