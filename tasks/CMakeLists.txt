# tasks: the cart-pole balancing protocol and the two-cue conditioning timeline.
add_library(cac_tasks
  cartpole_task.cpp
  cartpole_trial.cpp
  cartpole_boxes.cpp
  cartpole_rbf.cpp
  value_map.cpp
  cue_code.cpp
  cue_encoder.cpp
  sweep.cpp
  sweep_files.cpp
  sweep_journal.cpp
  sweep_lock.cpp
  sweep_plan.cpp
  sweep_resume.cpp
  sweep_seeds.cpp
  sweep_stats.cpp
  preset_store.cpp
  run_resolver.cpp
  trial_limits.cpp
  two_cue.cpp
  two_cue_experiment.cpp
)
target_include_directories(cac_tasks PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cac_tasks PUBLIC cac_base cac_core cac_sim PRIVATE Threads::Threads $<BUILD_INTERFACE:cac_warnings>)

# The sweep's MPI transport, a target of its own so that the build without MPI is unchanged.
if(CAC_WITH_MPI)
  add_library(cac_sweep_mpi sweep_mpi.cpp)
  target_link_libraries(cac_sweep_mpi PUBLIC cac_tasks PRIVATE MPI::MPI_CXX Threads::Threads $<BUILD_INTERFACE:cac_warnings>)
endif()
