# cac_base: the bottom layer every module may use — error types, the RNG, whole-file I/O, the
# params visitor, number text, CSV tables and child processes. It depends on no other module.
add_library(cac_base
  csv.cpp
  data_dir.cpp
  excerpt.cpp
  fileio.cpp
  interrupt.cpp
  json_input.cpp
  number.cpp
  subprocess.cpp
)
target_include_directories(cac_base PUBLIC ${PROJECT_SOURCE_DIR})
# The source tree holds presets/ for a binary run from its build tree (base/data_dir.h).
target_compile_definitions(cac_base PRIVATE CAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cac_base PUBLIC nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS}
                      PRIVATE cac_warnings)
