# `cmake --install`: the cac binary, its run-time data (share/cac), the static libraries and
# public headers with a CMake package (find_package(cac CONFIG) -> cac::base, cac::core, cac::sim,
# cac::tasks, cac::render), the docs; and the CPack settings of the Debian package.
include(CMakePackageConfigHelpers)

set(CAC_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cac)
set(CAC_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/cac)

# The libraries under their package names; the aliases let the build tree say the same names.
set(cac_exported cac_base cac_core cac_sim cac_cartpole cac_cues cac_presets cac_sweep cac_tasks)
if(CAC_WITH_RENDER)
  list(APPEND cac_exported cac_render)
endif()
foreach(lib ${cac_exported})
  string(REPLACE "cac_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
  add_library(cac::${short} ALIAS ${lib})
endforeach()

install(TARGETS cac RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The MPI plugin (tasks/sweep/mpi_load.h), where the binary looks for it: ../lib/cac/ from its
# folder, whatever the libdir (so bin/ must stay the binary's folder). Its own component, so that
# only the cac-mpi package needs Open MPI.
if(CAC_WITH_MPI)
  install(TARGETS cac_mpi LIBRARY DESTINATION lib/cac COMPONENT mpi)
endif()
install(TARGETS ${cac_exported} EXPORT cacTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Headers keep their module folder under cac/: #include <cac/core/agent.h>, as the tree includes
# them through build/include/cac/ (CMakeLists.txt).
foreach(module base core sim tasks)
  install(DIRECTORY ${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cac FILES_MATCHING
          PATTERN "*.h")
endforeach()
if(CAC_WITH_RENDER)
  install(DIRECTORY render DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cac FILES_MATCHING
          PATTERN "*.h")
endif()

install(EXPORT cacTargets NAMESPACE cac:: DESTINATION ${CAC_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cacConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cacConfig.cmake
                              INSTALL_DESTINATION ${CAC_CMAKE_INSTALL_DIR})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cacConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cacConfig.cmake ${PROJECT_BINARY_DIR}/cacConfigVersion.cmake
        DESTINATION ${CAC_CMAKE_INSTALL_DIR})

# pkg-config (cmake/cac.pc.in): the same static libraries in link order (a library before the
# ones it uses), with Requires: for the dependencies that ship a .pc of their own. The prefix is
# found from the .pc file's own folder, so the install can move.
set(CAC_PKGCONFIG_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH CAC_PC_PREFIX_FROM_PCDIR /${CAC_PKGCONFIG_INSTALL_DIR} /)
string(REGEX REPLACE "/$" "" CAC_PC_PREFIX_FROM_PCDIR "${CAC_PC_PREFIX_FROM_PCDIR}")
set(CAC_PC_REQUIRES "eigen3 nlohmann_json bullet-float64")
set(cac_pc_libs cac_sweep cac_presets cac_cues cac_cartpole)
if(CAC_WITH_RENDER)
  list(APPEND cac_pc_libs cac_render)
  string(APPEND CAC_PC_REQUIRES " osmesa libpng")
endif()
list(APPEND cac_pc_libs cac_sim cac_core cac_base)
list(TRANSFORM cac_pc_libs PREPEND "-l")
string(JOIN " " CAC_PC_LIBS ${cac_pc_libs})
configure_file(${CMAKE_CURRENT_LIST_DIR}/cac.pc.in ${PROJECT_BINARY_DIR}/cac.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cac.pc DESTINATION ${CAC_PKGCONFIG_INSTALL_DIR})

# Run-time data, found by base/data_dir.h relative to the binary or the Python module. The
# gnuplot scripts are compiled into the binary (apps/plot_scripts.cpp): no file needed.
if(EXISTS ${PROJECT_SOURCE_DIR}/presets)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/presets DESTINATION ${CAC_DATA_INSTALL_DIR})
endif()
install(FILES README.md CHANGELOG.md LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

# ---- The Debian packages: cpack -G DEB in the build folder -> cac_<version>_<arch>.deb and,
# with MPI, cac-mpi_<version>_<arch>.deb (the plugin alone, so that cac needs no Open MPI) ----
set(CPACK_PACKAGE_NAME cac)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL cac)
set(CPACK_DEBIAN_CAC_PACKAGE_NAME cac)
# The maintainer is the first author of CITATION.cff (the name and address of the commits), read
# from it so the two cannot differ; there is no project web page, so no Homepage field.
file(STRINGS ${PROJECT_SOURCE_DIR}/CITATION.cff cac_cff_author REGEX "^  - name: " LIMIT_COUNT 1)
file(STRINGS ${PROJECT_SOURCE_DIR}/CITATION.cff cac_cff_email REGEX "^    email: " LIMIT_COUNT 1)
string(REGEX REPLACE "^  - name: \"(.*)\"$" "\\1" cac_cff_author "${cac_cff_author}")
string(REGEX REPLACE "^    email: \"(.*)\"$" "\\1" cac_cff_email "${cac_cff_email}")
if(NOT cac_cff_author OR NOT cac_cff_email)
  message(FATAL_ERROR "CITATION.cff: no first author with name and email for the package maintainer")
endif()
set(CPACK_PACKAGE_VENDOR "${cac_cff_author}")
set(CPACK_PACKAGE_CONTACT "${cac_cff_author} <${cac_cff_email}>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Connectionist actor-critic on a Bullet cart-pole (Johard & Ruffaldi, ICRA 2014)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# DESTDIR staging, so that install(CODE) below sees the package's prefix (/usr) as it is.
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries of each package's files (Bullet, OSMesa, libpng; Open MPI for the plugin)
# are found by dpkg-shlibdeps; the Python module needs numpy at import.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_CAC_PACKAGE_DEPENDS "python3 (>= 3.11), python3-numpy")
# Plots and videos call these programs; without them `cac` says so and skips the figure.
set(CPACK_DEBIAN_CAC_PACKAGE_RECOMMENDS "gnuplot-nox, ffmpeg")
# The headers and the CMake package need the dependencies' headers to compile against; cac-mpi
# runs sweeps under mpirun or srun (a laptop never needs it, hence not a recommendation).
set(CPACK_DEBIAN_CAC_PACKAGE_SUGGESTS
    "cmake, pkg-config, libeigen3-dev, nlohmann-json3-dev, libbullet-dev, libosmesa6-dev, libpng-dev")
if(CAC_WITH_MPI)
  list(APPEND CPACK_COMPONENTS_ALL mpi)
  string(PREPEND CPACK_DEBIAN_CAC_PACKAGE_SUGGESTS "cac-mpi (= ${PROJECT_VERSION}), ")
  set(CPACK_DEBIAN_MPI_PACKAGE_NAME cac-mpi)
  # The plugin's table must be the binary's version (mpi_transport.h), hence the same cac.
  set(CPACK_DEBIAN_MPI_PACKAGE_DEPENDS "cac (= ${PROJECT_VERSION})")
  # Below the summary line (CPack puts CPACK_PACKAGE_DESCRIPTION_SUMMARY first).
  set(CPACK_DEBIAN_MPI_DESCRIPTION
      "MPI sweeps: the Open MPI plugin libcac_mpi.so, loaded by cac sweep under mpirun or srun.")
endif()
set(CPACK_GENERATOR DEB)
include(CPack)
