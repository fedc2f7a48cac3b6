# Fuzz targets of the input parsers (docs/robustness.md). With CAC_BUILD_FUZZ (scripts/fuzz.sh:
# clang-14, -fsanitize=fuzzer) each is a libFuzzer program; in the ordinary test build each is
# linked to replay_main.cpp instead and replays its corpus tests/fuzz/<target>/ (the seeds and
# every past crash) as the CTest test fuzz.<target>.corpus.
set(CAC_FUZZ_TARGETS policy config forces trials_csv sweep_json preset plot_text)
if(CAC_WITH_RENDER OR CAC_BUILD_FUZZ)
  list(APPEND CAC_FUZZ_TARGETS trajectory)
endif()

set(fuzz_exes)
foreach(t ${CAC_FUZZ_TARGETS})
  set(exe fuzz_${t})
  list(APPEND fuzz_exes ${exe})
  if(CAC_BUILD_FUZZ)
    add_executable(${exe} fuzz_${t}.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} fuzz_${t}.cpp replay_main.cpp)
    add_test(NAME fuzz.${t}.corpus COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/${t})
    set_tests_properties(fuzz.${t}.corpus PROPERTIES LABELS fuzz)
  endif()
  target_link_libraries(${exe} PRIVATE cac_tasks cac_warnings)
endforeach()
# The plot scripts are the apps' cac_plots library.
target_link_libraries(fuzz_plot_text PRIVATE cac_plots)
# The trajectory reader needs no GL: the fuzz build compiles it alone instead of all of render.
if(TARGET fuzz_trajectory)
  if(CAC_WITH_RENDER)
    target_link_libraries(fuzz_trajectory PRIVATE cac_render)
  else()
    target_sources(fuzz_trajectory PRIVATE ${PROJECT_SOURCE_DIR}/render/trajectory_csv.cpp)
  endif()
endif()
if(CAC_BUILD_FUZZ)
  add_custom_target(fuzz_all DEPENDS ${fuzz_exes})
endif()
