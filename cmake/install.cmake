# Installation (cmake --install) and the Debian package (cpack -G DEB):
# the CLI, a shared library libtethersim with the public headers and an
# exported CMake package (find_package(tethersim) -> tethersim::tethersim), a
# pkg-config file, the Python package, the default config and the shipped
# scenarios, in the places GNUInstallDirs names. The version everywhere is
# the project() line's.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# tethersim/version.h: the version as macros, for C++ users.
configure_file(${CMAKE_SOURCE_DIR}/cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/include/tethersim/version.h @ONLY)

# The shared library for C++ users: the static libraries' objects, linked
# against what they need (Bullet, YAML, assimp, the LP solvers) privately.
set(TETHERSIM_LIBRARIES tethersim_app tethersim_control tethersim_world tethersim_scenario tethersim_math)
set(TETHERSIM_OBJECTS)
foreach(lib ${TETHERSIM_LIBRARIES})
  list(APPEND TETHERSIM_OBJECTS $<TARGET_OBJECTS:${lib}>)
endforeach()
add_library(tethersim_library SHARED ${TETHERSIM_OBJECTS})
set_target_properties(tethersim_library PROPERTIES OUTPUT_NAME tethersim EXPORT_NAME tethersim
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The archives add nothing (their objects are in already) but their own
# dependencies.
target_link_libraries(tethersim_library PRIVATE ${TETHERSIM_LIBRARIES} PUBLIC Eigen3::Eigen)
target_compile_features(tethersim_library INTERFACE cxx_std_20)
target_include_directories(tethersim_library INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(tethersim::tethersim ALIAS tethersim_library)

# The public headers: what a C++ program needs to load a scenario, build and
# step a Simulation (or a bare World), command it and read its state, and
# write the CSV, with what they include. The others stay in the source tree.
set(TETHERSIM_PUBLIC_HEADERS
  app/atomic_file.h app/build_info.h app/run_folder.h app/run_metrics.h app/simulation.h app/timeseries_writer.h
  control/motion.h control/task_feasibility.h math/polyhedron.h
  scenario/input_error.h scenario/scenario.h scenario/scenario_loader.h
  state/sim_state.h world/world.h)
foreach(h ${TETHERSIM_PUBLIC_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES ${CMAKE_SOURCE_DIR}/include/tethersim/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tethersim/${dir}
          COMPONENT development)
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/generated/include/tethersim/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tethersim COMPONENT development)

install(TARGETS tethersim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS tethersim_library EXPORT tethersimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT development)

set(TETHERSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tethersim)
install(EXPORT tethersimTargets NAMESPACE tethersim:: DESTINATION ${TETHERSIM_CMAKE_DIR} COMPONENT development)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/tethersimConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/generated/tethersimConfig.cmake INSTALL_DESTINATION ${TETHERSIM_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same minor matches.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/tethersimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/tethersimConfig.cmake ${CMAKE_BINARY_DIR}/generated/tethersimConfigVersion.cmake
        DESTINATION ${TETHERSIM_CMAKE_DIR} COMPONENT development)
# The .pc file finds the prefix from its own place (relocatable).
file(RELATIVE_PATH TETHERSIM_PC_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${CMAKE_SOURCE_DIR}/cmake/tethersim.pc.in ${CMAKE_BINARY_DIR}/generated/tethersim.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/generated/tethersim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT development)

# Read-only data: the defaults (also compiled into the binary) and the scenarios.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tethersim/config)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tethersim/scenarios)
# The examples beside the scenarios they run (share/doc may be left out of
# minimal images by dpkg's path-exclude).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tethersim/examples)
# The job-array script `tethersim sweep --check` names.
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/slurm_sweep.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/tethersim/scripts)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The Python package where Debian's python3 looks for packaged modules
# (/usr/lib/python3/dist-packages under the prefix /usr). Under another prefix,
# put <prefix>/lib/python3/dist-packages on PYTHONPATH or set this.
set(TETHERSIM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package tethersim is installed, relative to the prefix")
if(TETHERSIM_BUILD_PYTHON)
  install(TARGETS tethersim_python LIBRARY DESTINATION ${TETHERSIM_PYTHON_INSTALL_DIR}/tethersim)
  install(FILES ${TETHERSIM_PYTHON_COPIES} DESTINATION ${TETHERSIM_PYTHON_INSTALL_DIR}/tethersim)
endif()

# The Debian package: one package, tethersim_<version>_<arch>.deb. The shared
# libraries it links are found by dpkg-shlibdeps; what it runs or includes
# at use is declared: Debian's python3 with numpy, the viewer's JavaScript
# libraries (read from /usr/share/javascript by tethersim view) and Eigen
# (the public headers' one dependency).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tethersim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "tethersim developers")
set(CPACK_PACKAGE_CONTACT "tethersim developers <tethersim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulator of small wheeled robots moving a large object through tethers")
set(CPACK_PACKAGE_DESCRIPTION "tethersim simulates robots that pull a block, cylinder or mesh through tethers \
(Bullet physics), with the grasp controller of a UC Berkeley report, attachment planning, parameter sweeps, \
a browser replay, a C++ library and a Python module.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy, libjs-three, libjs-dygraphs, libeigen3-dev (>= 3.4)")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-matplotlib, chromium")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
