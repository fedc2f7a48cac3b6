# cac_base: the bottom layer every module may use — error types, the RNG, whole-file I/O, the
# params visitor, number text, name suggestions, CSV tables and child processes. It depends on
# no other module.
add_library(cac_base
  csv.cpp
  excerpt.cpp
  fileio.cpp
  interrupt.cpp
  json_input.cpp
  number.cpp
  subprocess.cpp
  suggest.cpp
)
target_include_directories(cac_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cac_base PUBLIC nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE cac_warnings)
