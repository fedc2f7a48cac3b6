# python: the `cac` Python module. The compiled core `cac._cac` (pybind11) and the pure-Python
# package around it (Gymnasium classes, spaces) are assembled in build/python/cac, so that
# `PYTHONPATH=build/python python3 -c "import cac"` works straight after the build.
set(CAC_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/cac)

pybind11_add_module(cac_python_core MODULE
  src/module.cpp
  src/agent_binding.cpp
  src/env_binding.cpp
  src/env_core.cpp
  src/experiment_binding.cpp
  src/numpy_io.cpp
  src/rbf_binding.cpp
  src/render_binding.cpp
  src/settings.cpp
  src/vector_batch.cpp
  src/vector_binding.cpp
  src/vector_draws.cpp
  src/vector_fast.cpp
  src/vector_pool.cpp
  src/vector_restart.cpp
  src/vector_simd.cpp
)
# The vector env's SIMD kernels agree bit for bit only if the compiler fuses no multiply-add of
# its own (the fast loop's are explicit std::fma calls, the same in every kernel); the rules'
# loop vectorizes only with comparisons that may be made early (the files' heads say why; no
# value changes).
set_source_files_properties(src/vector_draws.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_source_files_properties(src/vector_fast.cpp PROPERTIES COMPILE_OPTIONS
                                                           "-ffp-contract=off;-fno-trapping-math")
set_target_properties(cac_python_core PROPERTIES OUTPUT_NAME _cac LIBRARY_OUTPUT_DIRECTORY
                                                                  ${CAC_PYTHON_DIR})
target_compile_definitions(cac_python_core PRIVATE CAC_VERSION="${PROJECT_VERSION}")
target_link_libraries(cac_python_core PRIVATE cac_tasks cac_core cac_sim cac_base cac_warnings)
if(CAC_WITH_RENDER)
  target_link_libraries(cac_python_core PRIVATE cac_render)
  target_compile_definitions(cac_python_core PRIVATE CAC_WITH_RENDER=1)
endif()
# The static libraries end up inside a shared object.
set(cac_libraries cac_base cac_core cac_sim cac_cartpole cac_cues cac_presets cac_sweep)
if(CAC_WITH_RENDER)
  list(APPEND cac_libraries cac_render)
endif()
set_target_properties(${cac_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python files, copied on every build that changed them (cac/ and its subpackage
# cac/gym/, the `python3 -m cac` command line).
file(GLOB CAC_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cac/*.py)
file(GLOB CAC_PYTHON_GYM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cac/gym/*.py)
set(copied)
foreach(src ${CAC_PYTHON_SOURCES} ${CAC_PYTHON_GYM_SOURCES})
  file(RELATIVE_PATH name ${CMAKE_CURRENT_SOURCE_DIR}/cac ${src})
  add_custom_command(OUTPUT ${CAC_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${CAC_PYTHON_DIR}/${name}
                     DEPENDS ${src})
  list(APPEND copied ${CAC_PYTHON_DIR}/${name})
endforeach()
add_custom_target(cac_python_files ALL DEPENDS ${copied})
add_dependencies(cac_python_core cac_python_files)

# `cmake --install` puts the package in the interpreter's site directory under the prefix
# (Debian's python3 reads PREFIX/lib/python3.X/dist-packages for PREFIX /usr/local).
set(cac_site_py "import sysconfig as s"
                "p = s.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''})"
                "debian = s.get_default_scheme() == 'posix_local'"
                "print((p.replace('site-packages', 'dist-packages') if debian else p).lstrip('/'))")
string(REPLACE ";" "\n" cac_site_py "${cac_site_py}")
execute_process(COMMAND ${Python_EXECUTABLE} -c "${cac_site_py}" OUTPUT_VARIABLE cac_site
                OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CAC_PYTHON_INSTALL_DIR ${cac_site} CACHE PATH "Where the cac package goes, under the prefix")
# A value of its own (-DCAC_PYTHON_INSTALL_DIR=...) is kept for every prefix.
set(CAC_PYTHON_INSTALL_DIR_SET FALSE)
if(NOT CAC_PYTHON_INSTALL_DIR STREQUAL cac_site)
  set(CAC_PYTHON_INSTALL_DIR_SET TRUE)
endif()
# Under the prefix /usr (the Debian package: cpack stages it with DESTDIR) the package goes where
# Debian's python3 looks for packaged modules, /usr/lib/python3/dist-packages; the prefix is
# only known at install time, hence install(CODE).
install(CODE "
  set(cac_py_dir \"${CAC_PYTHON_INSTALL_DIR}\")
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\" AND NOT \"${CAC_PYTHON_INSTALL_DIR_SET}\")
    set(cac_py_dir lib/python3/dist-packages)
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${cac_py_dir}/cac\" TYPE FILE
       FILES \"$<TARGET_FILE:cac_python_core>\" ${CAC_PYTHON_SOURCES})
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${cac_py_dir}/cac/gym\" TYPE FILE
       FILES ${CAC_PYTHON_GYM_SOURCES})
")
