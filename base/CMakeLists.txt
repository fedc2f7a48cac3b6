# cac_base: the bottom layer every module may use — error types, the RNG, whole-file I/O, the
# params visitor, number text, name suggestions, CSV tables, child processes and the run-time
# data folder. It depends on no other module.
add_library(cac_base
  csv.cpp
  data_dir.cpp
  excerpt.cpp
  fileio.cpp
  interrupt.cpp
  json_input.cpp
  number.cpp
  output.cpp
  params.cpp
  params_box.cpp
  subprocess.cpp
  suggest.cpp
)
target_include_directories(cac_base PUBLIC $<BUILD_INTERFACE:${CAC_INCLUDE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# data_dir.cpp's fallback when no installed share/cac is found: the tree this build came from.
set_source_files_properties(data_dir.cpp PROPERTIES
                            COMPILE_DEFINITIONS CAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cac_base PUBLIC nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS}
                      PRIVATE $<BUILD_INTERFACE:cac_warnings>)
