find_package(GTest REQUIRED)
include(GoogleTest)

# tethersim_test(name LABEL label LIBS lib...): one test binary per file, each
# GoogleTest case a CTest test carrying the label (unit, physics, cli, paper).
function(tethersim_test name)
  cmake_parse_arguments(T "" "LABEL" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE TETHERSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             TETHERSIM_BINARY="$<TARGET_FILE:tethersim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABEL} TIMEOUT 1500)
  if(T_LABEL STREQUAL "unit" OR T_LABEL STREQUAL "cli")
    set_property(GLOBAL APPEND PROPERTY TETHERSIM_UNIT_CLI_TESTS ${name})
  endif()
endfunction()

tethersim_test(statics_test LABEL physics LIBS tethersim_app)
tethersim_test(friction_creep_test LABEL physics LIBS tethersim_app)
tethersim_test(scenario_loader_test LABEL unit LIBS tethersim_scenario)
tethersim_test(object_shape_loader_test LABEL unit LIBS tethersim_scenario)
tethersim_test(resolved_scenario_test LABEL unit LIBS tethersim_scenario yaml-cpp)
tethersim_test(atomic_file_test LABEL unit LIBS tethersim_app)
tethersim_test(cli_test LABEL cli LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test tethersim)
tethersim_test(grasp_map_test LABEL unit LIBS tethersim_math)
tethersim_test(polyhedron_test LABEL unit LIBS tethersim_math)
tethersim_test(spatial_grasp_map_test LABEL unit LIBS tethersim_math)
tethersim_test(linear_programme_test LABEL unit LIBS tethersim_math)
tethersim_test(wrench_allocation_test LABEL unit LIBS tethersim_math)
target_include_directories(wrench_allocation_test PRIVATE ${CMAKE_SOURCE_DIR}/bench)   # the benchmark's problems
tethersim_test(controller_test LABEL unit LIBS tethersim_control)
tethersim_test(wrench_law_test LABEL unit LIBS tethersim_control)
tethersim_test(attachment_planner_test LABEL unit LIBS tethersim_control)
tethersim_test(winch_tracker_test LABEL unit LIBS tethersim_control)
tethersim_test(scene_json_test LABEL unit LIBS tethersim_app nlohmann_json::nlohmann_json)

# tethersim_scene_test(name LABEL label FILTER pattern KNOWN pattern): a
# binary of whole scenario runs; the cases matching FILTER carry the label,
# those matching KNOWN the label `known_failing` (strict targets not met yet,
# left out of scripts/test.sh).
function(tethersim_scene_test name)
  cmake_parse_arguments(T "" "LABEL;FILTER;KNOWN" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE tethersim_app GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE TETHERSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             TETHERSIM_BINARY="$<TARGET_FILE:tethersim>")
  add_dependencies(${name} tethersim)
  # COST: ctest -j starts these long runs before the short tests, so that the
  # short ones fill the cores at the end rather than one long run alone.
  gtest_discover_tests(${name} TEST_FILTER "${T_FILTER}" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${T_LABEL} TIMEOUT 1500 COST 100)
  if(T_KNOWN)
    gtest_discover_tests(${name} TEST_FILTER "${T_KNOWN}" TEST_SUFFIX .known DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS known_failing TIMEOUT 1500)
  endif()
endfunction()

# The paper scenarios (label `paper`), the spatial scenes of
# scenarios/spatial/ (`spatial`), the headline task under perturbed
# parameters (`robustness`).
tethersim_scene_test(paper_test LABEL paper FILTER "Paper.*:Paper/*" KNOWN "*KnownFailing*")
tethersim_scene_test(spatial_test LABEL spatial FILTER "Spatial.*:Spatial/*" KNOWN "SpatialKnownFailing/*")
tethersim_scene_test(shapes_test LABEL shapes FILTER "ShapesAtRest.*:ShapesRoll.*:Shapes/*" KNOWN "ShapesKnownFailing.*")
# What `tethersim plan-attachments` plans, run (`plan`).
tethersim_scene_test(plan_test LABEL plan FILTER "Plan*")
tethersim_scene_test(robustness_test LABEL robustness FILTER "Perturbed/*")
# The winch end against closed forms (`physics`; three at the default iterations known_failing).
tethersim_scene_test(winch_test LABEL physics FILTER "Winch.*" KNOWN "WinchKnownFailing.*")
# The thesis scene with 80 links and 1 g and 0.2 g tethers (`physics`).
tethersim_scene_test(tether_limits_test LABEL physics FILTER "LongChain.*:LightTether.*:InertiaFloor.*")
# Block-ground friction turned about z (label `physics`; the cases off Coulomb's cone known_failing).
tethersim_scene_test(ground_friction_test LABEL physics FILTER "Isotropic/*:BulletRows/*" KNOWN "Oblique/*")
tethersim_test(sweep_test LABEL cli LIBS)
add_dependencies(sweep_test tethersim)
# A sweep at scale (scripts/sweep_at_scale.py): 2,000 runs through 20 shards,
# one killed and resumed, merged; docs/sweeps.md has the 100,000-run figures.
add_test(NAME Sweep.AtScale COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/sweep_at_scale.py
         --runs 2000 --shards 20 --jobs 2 --binary $<TARGET_FILE:tethersim>)
set_tests_properties(Sweep.AtScale PROPERTIES LABELS scale TIMEOUT 900)
tethersim_test(bad_input_test LABEL cli LIBS)
add_dependencies(bad_input_test tethersim)
# The output budget: what output.* writes, the .gz tables, EstimateRunOutput against real runs.
tethersim_test(output_budget_test LABEL cli LIBS tethersim_app nlohmann_json::nlohmann_json)
add_dependencies(output_budget_test tethersim)
tethersim_test(plots_test LABEL cli LIBS)
add_dependencies(plots_test tethersim)

# The replay and sweep pages in a real headless Chromium (Debian's chromium,
# chromium-driver and python3-selenium under Debian's /usr/bin/python3).
foreach(case Replay Sweep BadInput)
  add_test(NAME Viewer.${case} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser_test.py ${case})
  set_tests_properties(Viewer.${case} PROPERTIES LABELS viewer TIMEOUT 300
    ENVIRONMENT "TETHERSIM_BINARY=$<TARGET_FILE:tethersim>;TETHERSIM_WORK=${CMAKE_CURRENT_BINARY_DIR}/viewer_${case}")
endforeach()

# The Python module's tests (pytest under the interpreter the module is built
# for, Debian's /usr/bin/python3), one CTest test per file, label `python`.
if(TETHERSIM_BUILD_PYTHON)
  foreach(case load stepping commands faults examples typing docs doc_commands)
    add_test(NAME Python.${case}
             COMMAND ${TETHERSIM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/python/tests/test_${case}.py)
    set_tests_properties(Python.${case} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TETHERSIM_BINARY=$<TARGET_FILE:tethersim>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
# Installed as a user installs it: cmake --install into a fresh prefix, then
# the CLI, the Python module and examples/cpp against the CMake package
# (scripts/package_test.sh; CI also builds and installs the .deb).
add_test(NAME Install.prefix COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/package_test.sh --prefix ${CMAKE_BINARY_DIR})
set_tests_properties(Install.prefix PROPERTIES LABELS install TIMEOUT 900)
# The report's experiments with winches, a mixed team and a 1 kg block (`winch`).
tethersim_scene_test(winch_scenes_test LABEL winch FILTER "Winch*-*KnownFailing*" KNOWN "*KnownFailing*")

# `unit_cli_tests`: what `ctest -L "unit|cli"` runs, and the tethersim binary
# the cli tests call; CI builds only these under the sanitizers.
get_property(unit_cli GLOBAL PROPERTY TETHERSIM_UNIT_CLI_TESTS)
add_custom_target(unit_cli_tests)
add_dependencies(unit_cli_tests tethersim ${unit_cli})
