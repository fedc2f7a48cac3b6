# tasks: the protocols, one sub-library per concern (tests/check_layering.sh holds their edges):
#   cartpole/ (cac_cartpole) the cart-pole balancing protocol: the task, the trial loop, the
#             input codes, the value map and the input limits
#   cues/     (cac_cues)     the two-cue conditioning experiment (the paper's Figure 3)
#   presets/  (cac_presets)  the presets as data (presets/) and the one run resolver
#   sweep/    (cac_sweep)    trials x time steps: plan, seeds, queue, journal, files, resume, lock,
#                            MPI (cac_sweep_mpi; its MPI calls in the plugin cac_mpi)
# cac_tasks is all four, for the binary, the Python module and the tests.
add_subdirectory(cartpole)
add_subdirectory(cues)
add_subdirectory(presets)
add_subdirectory(sweep)
add_library(cac_tasks INTERFACE)
target_link_libraries(cac_tasks INTERFACE cac_cartpole cac_cues cac_presets cac_sweep)
