# The tests mirror the modules: tests/<module>/test_*.cpp is one GoogleTest
# binary, arches_tests_<module>, linking what its row of cmake/modules.txt says
# (its module, and the scene builders where a test deposits a pile). Helpers sit
# in the folder of the lowest module they need (tests/core/cli_runner.h,
# tests/model/hand_made_configuration.h, tests/scene/pile_fixture.h,
# tests/engine/pile_diff.h) and are visible to the folders that reach it.
#
# ctest labels: `unit` (in-process), `cli` (tests/cli: they run the arches
# binary), and `slow` beside either for the tests that take more than 10 s here
# (tests/slow_tests.txt, measured; `ctest -LE slow` leaves them out).
find_package(GTest REQUIRED)
include(GoogleTest)

# "folder test-name seconds" rows of the slow tests.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/slow_tests.txt _slow_rows REGEX "^[a-z]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow_tests.txt)

function(arches_test_binary folder)
  cmake_parse_arguments(T "" "LABEL" "SOURCES" ${ARGN})
  set(row tests/${folder})
  set(target arches_tests_${folder})
  add_executable(${target} ${T_SOURCES})
  arches_row_libraries(libs ${row})
  target_link_libraries(${target} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
  # The helpers of every test folder this row reaches, its own first.
  arches_reach(reach ${ARCHES_ROW_${row}_LINKS})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
  foreach(m IN LISTS reach)
    if(NOT m STREQUAL folder AND IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${m})
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${m})
    endif()
  endforeach()
  # A module's own tests may read its private headers.
  if(folder IN_LIST ARCHES_LIBRARY_MODULES)
    target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src/${folder})
  endif()
  target_compile_definitions(${target} PRIVATE
    ARCHES_CLI="$<TARGET_FILE:arches_cli>" ARCHES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 LABELS "${T_LABEL}")
  # The slow ones get `slow` beside their label. gtest_discover_tests cannot pass a
  # list-valued property, so a file that ctest reads after the discovered tests sets it.
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_slow_labels.cmake)
  set(text "")
  set(slow_rows "")
  foreach(r IN LISTS _slow_rows)
    string(REGEX REPLACE "[ \t]+" ";" f "${r}")
    list(GET f 0 f_folder)
    list(GET f 1 f_test)
    if(f_folder STREQUAL folder)
      list(APPEND slow_rows ${f_test})
      string(APPEND text "set_tests_properties([=[${f_test}]=] PROPERTIES LABELS \"${T_LABEL};slow\")\n")
    endif()
  endforeach()
  if(slow_rows)
    file(GENERATE OUTPUT ${script} CONTENT "${text}")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
endfunction()

arches_test_binary(core LABEL unit SOURCES core/test_core.cpp)
arches_test_binary(stats LABEL unit SOURCES
  stats/test_bounded_series.cpp
  stats/test_convergence.cpp
  stats/test_normal_distribution.cpp
  stats/test_replica_statistics.cpp
  stats/test_split_rhat.cpp
  stats/test_steady_state.cpp
  stats/test_student_t.cpp
  stats/test_tap_series.cpp)
arches_test_binary(model LABEL unit SOURCES
  model/test_bond_order.cpp
  model/test_contact_law.cpp
  model/test_fabric.cpp
  model/test_packing_fraction.cpp
  model/test_portable_trigonometry.cpp
  model/test_stress.cpp
  model/test_wall_loads.cpp)
arches_test_binary(engine LABEL unit SOURCES
  engine/test_candidate_list.cpp
  engine/test_motion_lead.cpp
  engine/test_chronology.cpp
  engine/test_determinism.cpp
  engine/test_friction.cpp
  engine/test_integrator.cpp
  engine/test_pair_lanes.cpp
  engine/test_pile_memory.cpp
  engine/test_reorder.cpp
  engine/test_polydisperse.cpp
  engine/test_settled_pile.cpp)
target_link_libraries(arches_tests_engine PRIVATE box2d::box2d)  # the private headers use Box2D's
target_compile_options(arches_tests_engine PRIVATE -Wno-psabi)  # pair_lanes.h, see src/engine/CMakeLists.txt
arches_test_binary(box2d LABEL unit SOURCES box2d/test_box2d_embedding.cpp box2d/test_game_loop.cpp
  box2d/test_set_contact_law.cpp box2d/test_grain_field.cpp box2d/test_grain_sleep.cpp box2d/test_game_preset.cpp)
arches_test_binary(scene LABEL unit SOURCES
  scene/test_collisions.cpp
  scene/test_size_distribution.cpp
  scene/test_tiling.cpp)
arches_test_binary(protocol LABEL unit SOURCES protocol/test_equilibrium.cpp)
arches_test_binary(analysis LABEL unit SOURCES
  analysis/test_arches.cpp
  analysis/test_binned_samples.cpp
  analysis/test_gamma_min_replicas.cpp
  analysis/test_point_analysis.cpp
  analysis/test_supports.cpp
  analysis/test_tail_fit.cpp)
arches_test_binary(io LABEL unit SOURCES
  io/test_analysis_files.cpp
  io/test_checkpoint_versions.cpp
  io/test_lammps_data.cpp
  io/test_pile_state_codec.cpp
  io/test_scenario.cpp
  io/test_start_configuration.cpp)
arches_test_binary(run LABEL unit SOURCES run/test_dynamic_assignment.cpp)
arches_test_binary(cli LABEL cli SOURCES
  cli/test_analyze_cli.cpp
  cli/test_disk_full.cpp
  cli/test_export_cli.cpp
  cli/test_extend.cpp
  cli/test_external_start.cpp
  cli/test_interrupt.cpp
  cli/test_report.cpp
  cli/test_resume.cpp
  cli/test_physics_fingerprint.cpp
  cli/test_run_cli.cpp
  cli/test_run_lock.cpp
  cli/test_run_status.cpp
  cli/test_scenario_fuzz.cpp
  cli/test_shard_merge.cpp
  cli/test_status_cli.cpp
  cli/test_validation.cpp)
add_dependencies(arches_tests_cli arches_cli)

# ---- the layering (cmake/modules.txt) ----
# (a) every #include of the tree against the module table;
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layering_table COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_layers.py
  --root ${CMAKE_SOURCE_DIR})
# (b) the build refuses an upward include: the probe compiles against the engine with a
# header of the engine's own stack (control), and fails with one of io (scenario.h),
# whose include root the engine's targets do not have.
add_executable(arches_layering_control EXCLUDE_FROM_ALL layering/probe.cpp)
target_link_libraries(arches_layering_control PRIVATE arches_engine)
add_executable(arches_layering_upward EXCLUDE_FROM_ALL layering/probe.cpp)
target_link_libraries(arches_layering_upward PRIVATE arches_engine)
target_compile_definitions(arches_layering_upward PRIVATE ARCHES_PROBE_UPWARD)
add_test(NAME layering_probe_control
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target arches_layering_control)
add_test(NAME layering_upward_include_refused
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target arches_layering_upward)
# It passes only if the compile fails for the reason under test (not, say, a broken tree).
set_tests_properties(layering_upward_include_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "arches/scenario\\.h: No such file")
set_tests_properties(layering_table layering_probe_control layering_upward_include_refused PROPERTIES
  LABELS "unit;layering" TIMEOUT 300)
# The two probes build in the same tree: one after the other.
set_tests_properties(layering_probe_control layering_upward_include_refused PROPERTIES RESOURCE_LOCK build_tree)

# ---- beyond GoogleTest ----
# The example builds against an installed copy, as an application would.
add_test(NAME hello_pile_installed COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/examples/hello_pile/build_installed.cmake)
set_tests_properties(hello_pile_installed PROPERTIES TIMEOUT 300 LABELS "cli;slow" RESOURCE_LOCK build_tree)
# The report's claim rules on hand-written analysis files (tools/report/tests, pytest). Debian's
# python3 first, as `arches report` does: it is the one python3-numpy/-matplotlib/-pytest serve.
find_program(ARCHES_REPORT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(ARCHES_REPORT_PYTHON NAMES python3)
add_test(NAME report_python_tests
  COMMAND ${ARCHES_REPORT_PYTHON} -m pytest -q -p no:cacheprovider tools/report/tests
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(report_python_tests PROPERTIES LABELS "unit;slow;report;python" TIMEOUT 300
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# The reports published under docs/results/ regenerate byte for byte (uses ARCHES_REPORT_PYTHON).
include(${CMAKE_SOURCE_DIR}/cmake/committed_results.cmake)
# The paired equilibrium study on a 64-grain pile, one tap: it runs and writes its tables.
# tools/interim_analysis.sh: a study's finished chains analysed before the study is done.
add_test(NAME interim_analysis_tool
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/interim_analysis_test.sh $<TARGET_FILE:arches_cli>
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/interim_analysis_test)
set_tests_properties(interim_analysis_tool PROPERTIES TIMEOUT 120 LABELS "cli")

add_test(NAME equilibrium_paired_smoke COMMAND arches_equilibrium_paired --grains 64 --box-width 6 --gamma 3
  --taps 1 --seed 7 --only default,rolling,loose --out ${CMAKE_BINARY_DIR}/equilibrium_paired_smoke)
set_tests_properties(equilibrium_paired_smoke PROPERTIES TIMEOUT 300 LABELS "cli")
