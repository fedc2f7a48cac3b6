# cac: connectionist actor-critic simulation suite (Johard & Ruffaldi, ICRA 2014).
cmake_minimum_required(VERSION 3.20)
# The one version: `cac --version`, config.json, cac.__version__, the CMake package, the .deb and
# the wheel all read it from here (CHANGELOG.md says what each version changed).
project(cac VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CAC_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(CAC_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CAC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CAC_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(CAC_WITH_RENDER "Build the OSMesa renderer (needs libosmesa6-dev)" ON)
# libFuzzer programs of the input parsers (scripts/fuzz.sh sets it, with clang-14).
option(CAC_BUILD_FUZZ "Build the fuzz targets as libFuzzer programs (clang only)" OFF)
# MPI sweeps (mpirun/srun cac sweep): on by default when an MPI library is found.
# Only the C API is used: the deprecated C++ bindings are skipped.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(CAC_WITH_MPI "Build MPI sweeps (needs libopenmpi-dev)" ${MPI_CXX_FOUND})
if(CAC_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "CAC_WITH_MPI is on but no MPI library was found (install libopenmpi-dev)")
endif()

# Warnings for our own targets only (not for third-party headers). -Wswitch (also in -Wall,
# named for its role): a switch over a choice enum without `default:` must name every value.
add_library(cac_warnings INTERFACE)
target_compile_options(cac_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wswitch)
if(CAC_WERROR)
  target_compile_options(cac_warnings INTERFACE -Werror)
endif()
if(CAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Bullet in double precision: only the pkg-config module reaches the float64 build
# (it also defines BT_USE_DOUBLE_PRECISION). See docs/platform.md.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
if(CAC_WITH_RENDER)
  find_package(PNG REQUIRED)
  # Never link libGL next to OSMesa: it yields a NULL GL_RENDERER and black frames.
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()

include(GNUInstallDirs)
# The include root of the build tree, laid out as the installed one: build/include/cac/<module>
# is a link to the module's folder, so the tree includes its headers as a consumer does,
# "cac/core/agent.h", without moving a folder. The source root is on no include path: an
# include without cac/ does not compile. Every library puts this root on its public path.
set(CAC_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${CAC_INCLUDE_DIR}/cac)
foreach(module base core sim tasks render apps)
  set(link ${CAC_INCLUDE_DIR}/cac/${module})
  if(IS_SYMLINK ${link})
    file(READ_SYMLINK ${link} target)
    if(target STREQUAL ${PROJECT_SOURCE_DIR}/${module})
      continue()
    endif()
    file(REMOVE ${link})
  elseif(EXISTS ${link})
    message(FATAL_ERROR "${link} exists and is not the link to ${PROJECT_SOURCE_DIR}/${module}")
  endif()
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${module} ${link} SYMBOLIC)
endforeach()
# Every install rule belongs to the `cac` package unless it names another component (the MPI
# plugin is the `mpi` one: the cac-mpi package, cmake/install.cmake).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME cac)
add_subdirectory(base)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(tasks)
if(CAC_WITH_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(apps)

# Python bindings (python/): the `cac` module, on when pybind11 and Python 3 are found. Never in
# the sanitizer build: an ASan extension module needs libasan preloaded into an uninstrumented
# interpreter (docs/python.md). Pinned to Debian's interpreter, which has numpy, whatever
# `python3` comes first on PATH.
if(NOT CAC_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bindings")
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
endif()
set(CAC_PYTHON_DEFAULT OFF)
if(NOT CAC_SANITIZE AND Python_FOUND AND pybind11_FOUND)
  set(CAC_PYTHON_DEFAULT ON)
endif()
option(CAC_WITH_PYTHON "Build the Python module cac (needs pybind11-dev, python3-dev)"
       ${CAC_PYTHON_DEFAULT})
if(CAC_WITH_PYTHON)
  if(CAC_SANITIZE)
    message(FATAL_ERROR "CAC_WITH_PYTHON cannot be on with CAC_SANITIZE (see docs/python.md)")
  endif()
  if(NOT (Python_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "CAC_WITH_PYTHON is on but pybind11 or Python 3 was not found "
                        "(install pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
endif()

# Installed files, the CMake package and the Debian package (cmake/install.cmake).
include(cmake/install.cmake)

if(CAC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(CAC_BUILD_FUZZ AND NOT CAC_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
if(CAC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
