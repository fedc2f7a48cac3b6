# apps: the `cac` command-line binary. One cmd_*.cpp per subcommand, each self-registering.
file(GLOB CAC_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
if(NOT CAC_WITH_RENDER)
  list(FILTER CAC_COMMAND_SOURCES EXCLUDE REGEX "cmd_render\\.cpp$")
endif()
# The gnuplot scripts and their runner, a library of their own so that their tests and the
# plot-text fuzz target (tests/fuzz/fuzz_plot_text.cpp) link them without the commands.
add_library(cac_plots STATIC gnuplot.cpp plot_scripts.cpp plot_cues.cpp)
target_link_libraries(cac_plots PUBLIC cac_tasks cac_base PRIVATE cac_warnings)
add_executable(cac main.cpp cli_util.cpp task_help.cpp ${CAC_COMMAND_SOURCES})
target_compile_definitions(cac PRIVATE CAC_VERSION="${PROJECT_VERSION}")
target_link_libraries(cac PRIVATE cac_plots cac_tasks cac_sim cac_core cac_base CLI11::CLI11 Threads::Threads cac_warnings)
if(CAC_WITH_RENDER)
  target_link_libraries(cac PRIVATE cac_render)
endif()
if(CAC_WITH_MPI)
  target_link_libraries(cac PRIVATE cac_sweep_mpi)
  # Not linked, loaded by an MPI sweep: built with the binary so that mpirun finds it.
  add_dependencies(cac cac_mpi)
  target_compile_definitions(cac PRIVATE CAC_WITH_MPI=1)
endif()
