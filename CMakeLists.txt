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
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# ---- the library: one target per module of cmake/modules.txt (src/<module>/) ----
include(cmake/arches_modules.cmake)
add_subdirectory(src)
# Everything but the b2World embedding, for applications: arches::arches.
add_library(arches INTERFACE)
add_library(arches::arches ALIAS arches)
foreach(module IN LISTS ARCHES_LIBRARY_MODULES)
  if(NOT module STREQUAL "box2d")
    target_link_libraries(arches INTERFACE arches_${module})
  endif()
endforeach()

# Per-phase cycle counts of the step (tools/perf/tap_phase_profile.cpp): a build of
# its own, never the normal one.
option(ARCHES_PROFILE_STEP "engine prints its update and force cycles per step when a pile is destroyed" OFF)
if(ARCHES_PROFILE_STEP)
  target_compile_definitions(arches_engine PRIVATE ARCHES_PROFILE_STEP)
endif()

# ---- programs: the CLI, the benchmark, the study and performance tools ----
add_subdirectory(apps/arches)
add_subdirectory(bench)
add_subdirectory(tools)

# ---- tests ----
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# ---- installation: find_package(arches) for applications (examples/hello_pile builds against it) ----
get_property(ARCHES_INSTALLED_TARGETS GLOBAL PROPERTY ARCHES_INSTALLED_TARGETS)
install(TARGETS arches ${ARCHES_INSTALLED_TARGETS} EXPORT archesTargets
  ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
include(CMakePackageConfigHelpers)
install(EXPORT archesTargets NAMESPACE arches:: DESTINATION lib/cmake/arches)
configure_package_config_file(cmake/archesConfig.cmake.in ${CMAKE_BINARY_DIR}/archesConfig.cmake
  INSTALL_DESTINATION lib/cmake/arches)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/archesConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/archesConfig.cmake ${CMAKE_BINARY_DIR}/archesConfigVersion.cmake
  DESTINATION lib/cmake/arches)
install(TARGETS arches_cli RUNTIME DESTINATION bin)
install(DIRECTORY tools/report/ DESTINATION share/arches/report FILES_MATCHING PATTERN "*.py"
  PATTERN "tests" EXCLUDE)
# Every module's public headers, flat under include/arches/ (box2d's under include/arches/box2d/).
foreach(module IN LISTS ARCHES_LIBRARY_MODULES)
  install(DIRECTORY src/${module}/include/arches DESTINATION include)
endforeach()

# ---- interactive viewer (only if GLFW, OpenGL and Dear ImGui are found; after the tests: it adds one) ----
add_subdirectory(apps/viewer)
# ---- the MPI launcher (only if an MPI library is found; adds one test) ----
add_subdirectory(apps/arches_mpi)
