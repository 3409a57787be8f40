cmake_minimum_required(VERSION 3.20)
project(arches VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Several build trees of the same sources (one per engineer, CI) share compiled
# objects through ccache when it is installed; it never changes the result.
find_program(ARCHES_CCACHE ccache)
if(ARCHES_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ARCHES_CCACHE})
endif()

# Determinism: no fused multiply-add contraction, no fast-math, and no
# -march=native (the same source must give the same bits on every x86-64 CI box).
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)

find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# ---- the library: engine, contact law, scene builders, protocol, analysis, io ----
file(GLOB ARCHES_SOURCES CONFIGURE_DEPENDS
  src/contact_law/*.cpp src/engine/*.cpp src/scene/*.cpp
  src/protocol/*.cpp src/analysis/*.cpp src/io/*.cpp)
add_library(arches ${ARCHES_SOURCES})
add_library(arches::arches ALIAS arches)
target_include_directories(arches
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(arches PRIVATE box2d::box2d PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(arches PUBLIC ARCHES_VERSION="${PROJECT_VERSION}")

# ---- the CLI ----
file(GLOB ARCHES_APP_SOURCES CONFIGURE_DEPENDS apps/arches/*.cpp)
add_executable(arches_cli ${ARCHES_APP_SOURCES})
set_target_properties(arches_cli PROPERTIES OUTPUT_NAME arches)
target_link_libraries(arches_cli PRIVATE arches CLI11::CLI11)
# `arches report` finds tools/report/make_report.py in this source tree or, installed, in share/arches/report.
target_compile_definitions(arches_cli PRIVATE ARCHES_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ARCHES_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}")

# ---- the paired equilibrium study (docs/equilibrium.md) ----
add_executable(arches_equilibrium_paired tools/equilibrium_paired.cpp)
target_link_libraries(arches_equilibrium_paired PRIVATE arches CLI11::CLI11)

# ---- embedding in an application's b2World (the only place Box2D types are public) ----
file(GLOB ARCHES_BOX2D_SOURCES CONFIGURE_DEPENDS src/box2d/*.cpp)
add_library(arches_box2d ${ARCHES_BOX2D_SOURCES})
add_library(arches::arches_box2d ALIAS arches_box2d)
target_include_directories(arches_box2d PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(arches_box2d PUBLIC arches box2d::box2d)

# ---- benchmarks ----
file(GLOB ARCHES_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(ARCHES_BENCH_SOURCES)
  add_executable(arches_bench ${ARCHES_BENCH_SOURCES})
  target_link_libraries(arches_bench PRIVATE arches)
  target_include_directories(arches_bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(arches_bench PRIVATE CLI11::CLI11)
  target_compile_definitions(arches_bench PRIVATE ARCHES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# ---- tests ----
include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  file(GLOB ARCHES_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(arches_tests ${ARCHES_TEST_SOURCES})
  target_link_libraries(arches_tests PRIVATE arches GTest::gtest GTest::gtest_main)
  target_include_directories(arches_tests PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(arches_tests PRIVATE
    ARCHES_CLI="$<TARGET_FILE:arches_cli>" ARCHES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(arches_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endif()

install(TARGETS arches EXPORT archesTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
install(TARGETS arches_box2d EXPORT archesTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
# find_package(arches) for applications (examples/hello_pile builds against this).
include(CMakePackageConfigHelpers)
install(EXPORT archesTargets NAMESPACE arches:: DESTINATION lib/cmake/arches)
configure_package_config_file(cmake/archesConfig.cmake.in ${CMAKE_BINARY_DIR}/archesConfig.cmake
  INSTALL_DESTINATION lib/cmake/arches)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/archesConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/archesConfig.cmake ${CMAKE_BINARY_DIR}/archesConfigVersion.cmake
  DESTINATION lib/cmake/arches)
if(BUILD_TESTING)
  target_link_libraries(arches_tests PRIVATE arches_box2d)
  # The example builds against an installed copy, as an application would.
  add_test(NAME hello_pile_installed COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/examples/hello_pile/build_installed.cmake)
  set_tests_properties(hello_pile_installed PROPERTIES TIMEOUT 300)
  # The report's claim rules on hand-written analysis files (tools/report/tests, pytest). Debian's
  # python3 first, as `arches report` does: it is the one python3-numpy/-matplotlib/-pytest serve.
  find_program(ARCHES_REPORT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(ARCHES_REPORT_PYTHON NAMES python3)
  add_test(NAME report_python_tests
    COMMAND ${ARCHES_REPORT_PYTHON} -m pytest -q -p no:cacheprovider tools/report/tests
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(report_python_tests PROPERTIES LABELS "report;python" TIMEOUT 300
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  include(cmake/committed_results.cmake)
  # The paired equilibrium study on a 64-grain pile, one tap: it runs and writes its tables.
  add_test(NAME equilibrium_paired_smoke COMMAND arches_equilibrium_paired --grains 64 --box-width 6 --gamma 3
    --taps 1 --seed 7 --only default,rolling,loose --out ${CMAKE_BINARY_DIR}/equilibrium_paired_smoke)
  set_tests_properties(equilibrium_paired_smoke PROPERTIES TIMEOUT 300)
endif()
install(TARGETS arches_cli RUNTIME DESTINATION bin)
install(DIRECTORY tools/report/ DESTINATION share/arches/report FILES_MATCHING PATTERN "*.py"
  PATTERN "tests" EXCLUDE)
install(DIRECTORY include/arches DESTINATION include)

# ---- interactive viewer (only if GLFW, OpenGL and Dear ImGui are found; after the tests: it adds one) ----
add_subdirectory(apps/viewer)
# ---- the MPI launcher (only if an MPI library is found; adds one test) ----
add_subdirectory(apps/arches_mpi)
