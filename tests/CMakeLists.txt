# Test suites: tests/<module>/<source>_test.cpp mirrors <module>/<source>.cpp one to one.
# Each module's test files are one executable, <module>_tests, linked to the module; CLI smoke
# tests live in tests/apps/*.cmake (one file per subcommand). CTest labels: `unit` for these,
# with the module's name; a suite whose name ends in `_slow` (minutes under the sanitizers) is
# labelled `slow` instead of `unit`, so the sanitizer stage leaves it out by label.
set(CAC_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(cac_module_tests module)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  set(target ${module}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE cac_${module} GTest::gtest_main cac_warnings)
  gtest_discover_tests(${target} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
                       TEST_FILTER "-*_slow.*:*_slow/*" PROPERTIES LABELS "unit;${module}")
  gtest_discover_tests(${target} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
                       TEST_FILTER "*_slow.*:*_slow/*" PROPERTIES LABELS "slow;${module}")
endfunction()

# The test data folder, an absolute path, only where it is read: a compile of the other test
# files does not depend on where the tree is, so a copy of it elsewhere (the recipe test,
# tests/docs/recipe_test.py) finds them in the compiler cache.
set_source_files_properties(base/data_dir_test.cpp core/agent_test.cpp
                            tasks/cartpole/cartpole_trial_test.cpp
                            PROPERTIES COMPILE_DEFINITIONS CAC_TEST_DATA_DIR="${CAC_TEST_DATA_DIR}")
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
  gtest_discover_tests(apps_${name} TEST_PREFIX "apps." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "unit;apps")
endforeach()

# CLI smoke and bad-input tests, run against the built binary.
set(CAC_BIN $<TARGET_FILE:cac>)
# The default learner of the default task, as its file says: tests that run `cac train` without
# --algo expect it from there rather than pin a name (a task's default may move to a new preset).
set(cac_paper_task ${PROJECT_SOURCE_DIR}/presets/tasks/paper2014.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${cac_paper_task})
file(READ ${cac_paper_task} cac_paper_task_json)
string(JSON CAC_DEFAULT_ALGO GET "${cac_paper_task_json}" default_algo)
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
# docs/sweep.md's sbatch script under a one-node Slurm started for the test (tests/slurm/): the
# time limit's exit 143 with the finished trials kept, the resume, the threaded run's trials.
# About 6 minutes (345 s alone; the sweep is sized to outlast the one-minute limit at three
# times the reference pace, so a loaded machine can take longer: timeout 900 s), plus about 15 s to
# install slurm-wlm and munge where missing; skipped (77) where they cannot be installed or the
# daemons cannot run (not root). Not under the sanitizers: Open MPI's leaks (docs/sweep.md).
if(CAC_WITH_MPI AND NOT CAC_SANITIZE)
  add_test(NAME slurm.sbatch_time_limit
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh ${CAC_BIN}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test_out/slurm)
  set_tests_properties(slurm.sbatch_time_limit PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                       LABELS slurm)
endif()
# The fuzz targets' corpus replays (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# The docs (label docs): every repository path README.md, docs/ and presets/README.md name
# exists and none points outside the repository (check_paths.py); every command of their fenced
# blocks runs as written, runs smaller (a long one) or is skipped with a reason, as
# tests/docs/commands.tsv says, and a command it does not list fails (check_commands.py; about
# 60 s on 2 loaded cores, budget 90 s; not in the sanitizer build, whose -O0 training runs would
# take many times that to test the docs, not the code). Debian's python3, stdlib only.
if(DEFINED Python_EXECUTABLE)
  set(cac_docs_python ${Python_EXECUTABLE})
else()
  find_program(cac_docs_python NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
endif()
add_test(NAME docs.paths
         COMMAND ${cac_docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_paths.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.paths PROPERTIES LABELS docs)
if(NOT CAC_SANITIZE)
  add_test(NAME docs.commands
           COMMAND ${cac_docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_commands.py
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.commands PROPERTIES LABELS docs TIMEOUT 600)
endif()

# The recipes of docs/architecture.md ("How to add ..."), followed in a scratch copy of the tree
# under test_out/recipe/ (tests/docs/recipe_test.py): a throwaway part of each kind, built, its
# unit tests and the preset tests run, one epoch trained with each, the copy removed. It builds
# cac, core_tests and tasks_tests once more, through this build's compiler cache
# (scripts/build.sh uses ccache when installed): 12 s warm, 77 s when the parts are new to the
# cache, 533 s without it (2 cores). Labels recipe and slow; not in the sanitizer build.
if(NOT CAC_SANITIZE)
  add_test(NAME recipe.parts
           COMMAND ${cac_docs_python} ${CMAKE_CURRENT_SOURCE_DIR}/docs/recipe_test.py
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(recipe.parts PROPERTIES LABELS "recipe;slow" TIMEOUT 1200 PROCESSORS 2
                       SKIP_RETURN_CODE 77)
endif()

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
  set(cac_install_mpirun "")
  if(CAC_WITH_MPI)
    set(cac_install_mpirun ${MPIEXEC_EXECUTABLE})
  endif()
  add_test(NAME install.deb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_VERSION} "${cac_install_python}" "${cac_install_mpirun}")
  set_tests_properties(install.deb PROPERTIES TIMEOUT 300)
  # The wheel and `pip install .` of the Python module, each into a venv (it compiles the module
  # and the libraries once more, in build-py/: 360 s on 2 cores, about 60 s when ccache holds the
  # suite's own compiles, as it does after scripts/build.sh).
  if(CAC_WITH_PYTHON)
    add_test(NAME install.wheel
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/wheel_test.sh ${PROJECT_SOURCE_DIR}
                     ${PROJECT_VERSION} ${Python_EXECUTABLE})
    set_tests_properties(install.wheel PROPERTIES TIMEOUT 1200)
  endif()
endif()

# Labels of the tests named here and in tests/apps/*.cmake, by their prefix (the unit tests'
# labels are set where they are discovered): `ctest -L cli`, `-LE 'slow|mpi'`. The MPI ones
# carry `mpi` as well, so a stage without MPI (the sanitizer build) leaves them out by label.
get_property(cac_named_tests DIRECTORY PROPERTY TESTS)
foreach(t ${cac_named_tests})
  string(REGEX MATCH "^[a-z]+" prefix "${t}")
  set(labels "")
  if(prefix STREQUAL "cli")
    set(labels cli)
  elseif(prefix STREQUAL "python")
    set(labels python)
  elseif(prefix STREQUAL "install")
    set(labels install)
  elseif(prefix STREQUAL "slurm")
    set(labels "slurm;mpi")
  elseif(prefix STREQUAL "layering" OR prefix STREQUAL "docs")
    set(labels docs)
  endif()
  if(t MATCHES "mpi")
    list(APPEND labels mpi)
  endif()
  if(labels)
    set_tests_properties(${t} PROPERTIES LABELS "${labels}")
  endif()
endforeach()
