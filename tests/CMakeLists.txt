# Test suites: tests/<module>/<source>_test.cpp mirrors <module>/<source>.cpp one to one.
# Each test file becomes its own executable linked to its module; CLI smoke tests live in
# tests/apps/*.cmake (one file per subcommand).
set(CAC_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(cac_module_tests module)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${module}_${name})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE cac_${module} GTest::gtest_main cac_warnings)
    target_compile_definitions(${target} PRIVATE CAC_TEST_DATA_DIR="${CAC_TEST_DATA_DIR}")
    gtest_discover_tests(${target} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

cac_module_tests(base)
cac_module_tests(core)
cac_module_tests(sim)
cac_module_tests(tasks)
if(CAC_WITH_RENDER)
  cac_module_tests(render)
endif()

# The apps' plot scripts (cac_plots), the one part of apps/ with unit tests: tests/apps/*_test.cpp.
file(GLOB apps_unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*_test.cpp)
foreach(src ${apps_unit_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(apps_${name} ${src})
  target_link_libraries(apps_${name} PRIVATE cac_plots GTest::gtest_main cac_warnings)
  gtest_discover_tests(apps_${name} TEST_PREFIX "apps." DISCOVERY_TIMEOUT 60)
endforeach()

# CLI smoke and bad-input tests, run against the built binary.
set(CAC_BIN $<TARGET_FILE:cac>)
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cmake)
foreach(f ${cli_tests})
  include(${f})
endforeach()

# The Python module's pytest suite (python/tests), with the interpreter the module was built for
# (it needs numpy and pytest: scripts/install-deps.sh installs both).
if(CAC_WITH_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE cac_python_test_deps OUTPUT_QUIET ERROR_QUIET)
  if(NOT cac_python_test_deps EQUAL 0)
    message(WARNING "${Python_EXECUTABLE} lacks numpy or pytest: the Python tests fail until "
                    "scripts/install-deps.sh installs python3-numpy and python3-pytest")
  endif()
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/python/tests
                   --ignore=${PROJECT_SOURCE_DIR}/python/tests/with_gymnasium)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CAC_BIN=$<TARGET_FILE:cac>;PYTHONDONTWRITEBYTECODE=1")
  # The same module against the real Gymnasium, from ../shared/third_party (skipped without).
  add_test(NAME python.gymnasium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_gymnasium.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${Python_EXECUTABLE})
  set_tests_properties(python.gymnasium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "CAC_BIN=$<TARGET_FILE:cac>")
endif()
# The fuzz targets' corpus replays (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# Layering: only sim includes Bullet, only render includes GL, core includes no other module.
add_test(NAME layering.includes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})

# `cmake --install` into a scratch prefix and a find_package(cac) consumer built against it
# (tests/install/): about 30 s, most of it the consumer's compile. Not in the sanitizer build:
# its instrumented libraries are not what an install ships (nor link without -fsanitize).
if(NOT CAC_SANITIZE)
  set(cac_install_python "")
  if(CAC_WITH_PYTHON)
    set(cac_install_python ${Python_EXECUTABLE})
  endif()
  add_test(NAME install.consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} "${cac_install_python}")
  set_tests_properties(install.consumer PROPERTIES TIMEOUT 300)
  # The Debian package (cpack -G DEB), unpacked into a scratch root and run from there.
  add_test(NAME install.deb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION} "${cac_install_python}")
  set_tests_properties(install.deb PROPERTIES TIMEOUT 300)
  # The wheel and `pip install .` of the Python module, each into a venv (it compiles the module
  # and the libraries once more, in build-pip/).
  if(CAC_WITH_PYTHON)
    add_test(NAME install.wheel
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/wheel_test.sh ${PROJECT_SOURCE_DIR}
                     ${PROJECT_VERSION} ${Python_EXECUTABLE})
    set_tests_properties(install.wheel PROPERTIES TIMEOUT 1200)
  endif()
endif()
