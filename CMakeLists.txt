cmake_minimum_required(VERSION 3.22)
project(tethersim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The static libraries are linked into the Python module too, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TETHERSIM_BUILD_TESTS "Build the test suite" ON)
option(TETHERSIM_BUILD_BENCHMARKS "Build the Google Benchmark cases in bench/" OFF)
option(TETHERSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TETHERSIM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
# The Python module is built for Debian's interpreter (which has numpy), not
# whichever python3 comes first on PATH.
set(TETHERSIM_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python the tethersim module is built for")

add_compile_options(-Wall -Wextra -Wpedantic)
if(TETHERSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TETHERSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TETHERSIM_FUZZ needs clang (libFuzzer): configure a fresh build folder with CXX=clang++")
  endif()
  # A sanitizer report stops the fuzzer, so that it fails the run.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
# GLPK ships no pkg-config file (Debian's libglpk-dev).
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# The files in config/ and scenarios/default.yaml are compiled into the binary,
# so that tethersim runs from any folder with the defaults it was built with.
set(EMBEDDED_FILES
  config/world.yaml config/solver.yaml config/block.yaml config/tether.yaml
  config/robot.yaml config/control.yaml config/run.yaml config/plan.yaml scenarios/default.yaml)
set(EMBED_CPP ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
set(EMBED_INPUTS)
foreach(f ${EMBEDDED_FILES})
  list(APPEND EMBED_INPUTS ${CMAKE_SOURCE_DIR}/${f})
endforeach()
string(REPLACE ";" "," EMBEDDED_FILES_ARG "${EMBEDDED_FILES}")
add_custom_command(
  OUTPUT ${EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBED_CPP} -DROOT=${CMAKE_SOURCE_DIR}
          -DFILES=${EMBEDDED_FILES_ARG} -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${EMBED_INPUTS} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding config/ and the default scenario")

# The replay page's own HTML and JavaScript, compiled in the same way
# (the libraries it inlines are read from /usr/share/javascript at view time).
set(VIEWER_FILES viewer/replay.html viewer/replay.js viewer/sweep_index.html)
set(VIEWER_CPP ${CMAKE_BINARY_DIR}/generated/viewer_files.cpp)
set(VIEWER_INPUTS)
foreach(f ${VIEWER_FILES})
  list(APPEND VIEWER_INPUTS ${CMAKE_SOURCE_DIR}/${f})
endforeach()
string(REPLACE ";" "," VIEWER_FILES_ARG "${VIEWER_FILES}")
add_custom_command(
  OUTPUT ${VIEWER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${VIEWER_CPP} -DROOT=${CMAKE_SOURCE_DIR} -DFUNCTION=ViewerFiles
          -DFILES=${VIEWER_FILES_ARG} -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${VIEWER_INPUTS} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the replay page")

# Pure computation: Eigen only, no Bullet, no I/O.
add_library(tethersim_math STATIC
  src/math/grasp_map.cpp
  src/math/linear_programme.cpp
  src/math/spatial_force.cpp
  src/math/spatial_grasp_map.cpp
  src/math/support_set.cpp
  src/math/polyhedron.cpp
  src/math/convex_hull_xy.cpp
  src/math/wrench_allocation.cpp)
target_include_directories(tethersim_math PUBLIC include)
target_include_directories(tethersim_math PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(tethersim_math PUBLIC Eigen3::Eigen PRIVATE PkgConfig::CLP ${GLPK_LIBRARY})

# Scenario files: YAML in, validated plain structs out.
add_library(tethersim_scenario STATIC
  src/scenario/input_error.cpp
  src/scenario/input_file.cpp
  src/scenario/key_path.cpp
  src/scenario/name_rule.cpp
  src/scenario/schema.cpp
  src/scenario/yaml_layers.cpp
  src/scenario/scenario_fields.cpp
  src/scenario/scenario_loader.cpp
  src/scenario/resolved_scenario.cpp
  src/scenario/embedded_config.cpp
  src/scenario/initial_pose.cpp
  src/scenario/object_geometry.cpp
  src/scenario/mesh_file.cpp
  src/scenario/sweep_spec.cpp
  ${EMBED_CPP})
target_include_directories(tethersim_scenario PUBLIC include PRIVATE src)
target_link_libraries(tethersim_scenario PUBLIC tethersim_math Eigen3::Eigen PRIVATE yaml-cpp assimp::assimp)

# The physics: the only library that sees Bullet.
add_library(tethersim_world STATIC
  src/world/world.cpp
  src/world/bullet_scene.cpp
  src/world/tether_chain_build.cpp
  src/world/tether_chain_step.cpp
  src/world/tether_chain_read.cpp
  src/world/rope_constraint.cpp
  src/world/drum_limit.cpp
  src/world/unilateral_row.cpp
  src/world/winch_drum.cpp
  src/world/robot_body.cpp
  src/world/bullet_info.cpp
  src/world/direct_row_solve.cpp
  src/world/multibody_solver.cpp
  src/world/object_shape.cpp)
target_include_directories(tethersim_world PUBLIC include PRIVATE src)
target_link_libraries(tethersim_world PUBLIC tethersim_scenario Eigen3::Eigen PRIVATE PkgConfig::BULLET)

# Controllers: pure computation over the world's plain state.
add_library(tethersim_control STATIC
  src/control/object_estimate.cpp
  src/control/pose_target.cpp
  src/control/control_mode.cpp
  src/control/tip_guard.cpp
  src/control/wrench_law.cpp
  src/control/ground_contacts.cpp
  src/control/robot_limits.cpp
  src/control/progress_monitor.cpp
  src/control/motion.cpp
  src/control/task_feasibility.cpp
  src/control/planner_geometry.cpp
  src/control/surface_points.cpp
  src/control/attachment_candidates.cpp
  src/control/planned_scenario.cpp
  src/control/waystations.cpp
  src/control/plan_score.cpp
  src/control/attachment_search.cpp
  src/control/grasp_controller.cpp
  src/control/tension_tracker.cpp
  src/control/winch_tracker.cpp
  src/control/station_keeping.cpp
  src/control/repositioner.cpp
  src/control/controller_bank.cpp)
target_include_directories(tethersim_control PUBLIC include PRIVATE src)
target_link_libraries(tethersim_control PUBLIC tethersim_math tethersim_scenario)

# Running a scenario: the loop, writers, summaries.
add_library(tethersim_app STATIC
  src/app/atomic_file.cpp
  src/app/gzip.cpp
  src/app/timeseries_writer.cpp
  src/app/output_columns.cpp
  src/app/output_estimate.cpp
  src/app/run_metrics.cpp
  src/app/simulation.cpp
  src/app/scene_json.cpp
  src/app/run_folder.cpp
  src/app/run_command.cpp
  src/app/analyze_command.cpp
  src/app/plan_command.cpp
  src/app/command_line.cpp
  src/app/json_input.cpp
  src/app/output_path.cpp
  src/app/run_folder_input.cpp
  src/app/sweep_folder.cpp
  src/app/sweep_command.cpp
  src/app/sweep_check.cpp
  src/app/sweep_run.cpp
  src/app/disk_space.cpp
  src/app/view_command.cpp
  src/app/replay_page.cpp
  src/app/sweep_index_page.cpp
  src/app/build_info.cpp
  ${VIEWER_CPP})
# The sources' git commit, refreshed at every build (cmake/git_commit.cmake).
add_custom_target(tethersim_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/tethersim_git_commit.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/tethersim_git_commit.h
  COMMENT "" VERBATIM)
add_dependencies(tethersim_app tethersim_git_commit)
target_include_directories(tethersim_app PUBLIC include PRIVATE ${CMAKE_BINARY_DIR}/generated)
# The version is the project() line's, here and in the packages (cmake/install.cmake).
target_compile_definitions(tethersim_app PRIVATE TETHERSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(tethersim_app PUBLIC tethersim_world tethersim_control
  PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog CLI11::CLI11 ZLIB::ZLIB)

add_executable(tethersim src/app/main.cpp)
target_link_libraries(tethersim PRIVATE tethersim_app spdlog::spdlog)

# The Python module `tethersim` (python/): on by default when pybind11 is
# found, off under the sanitizers (their runtime cannot be loaded into python3).
set(PYTHON_EXECUTABLE ${TETHERSIM_PYTHON})
find_package(pybind11 CONFIG QUIET)
set(TETHERSIM_PYTHON_DEFAULT OFF)
if(pybind11_FOUND AND NOT TETHERSIM_SANITIZE AND NOT TETHERSIM_FUZZ)
  set(TETHERSIM_PYTHON_DEFAULT ON)
endif()
option(TETHERSIM_BUILD_PYTHON "Build the Python module (needs pybind11)" ${TETHERSIM_PYTHON_DEFAULT})
if(TETHERSIM_BUILD_PYTHON)
  find_package(pybind11 CONFIG REQUIRED)
  # A package: tethersim/__init__.py over the extension tethersim._tethersim,
  # with its type stubs (PEP 561), laid out in build/python as installed.
  pybind11_add_module(tethersim_python python/tethersim_module.cpp)
  set_target_properties(tethersim_python PROPERTIES OUTPUT_NAME _tethersim
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/tethersim)
  target_link_libraries(tethersim_python PRIVATE tethersim_app)
  set(TETHERSIM_PYTHON_FILES python/tethersim/__init__.py python/tethersim/__init__.pyi python/tethersim/py.typed)
  set(TETHERSIM_PYTHON_COPIES)
  foreach(f ${TETHERSIM_PYTHON_FILES})
    get_filename_component(name ${f} NAME)
    add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/tethersim/${name}
                       COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/${f} ${CMAKE_BINARY_DIR}/python/tethersim/${name}
                       DEPENDS ${CMAKE_SOURCE_DIR}/${f})
    list(APPEND TETHERSIM_PYTHON_COPIES ${CMAKE_BINARY_DIR}/python/tethersim/${name})
  endforeach()
  add_custom_target(tethersim_python_files ALL DEPENDS ${TETHERSIM_PYTHON_COPIES})
  add_dependencies(tethersim_python tethersim_python_files)
endif()

include(cmake/install.cmake)

if(TETHERSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TETHERSIM_FUZZ)
  add_executable(scenario_fuzzer fuzz/scenario_fuzzer.cpp)
  # The readers of view and sweep-merge are private to tethersim_app (src/app).
  target_include_directories(scenario_fuzzer PRIVATE src/app)
  target_link_libraries(scenario_fuzzer PRIVATE tethersim_app nlohmann_json::nlohmann_json)
  target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
if(TETHERSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
