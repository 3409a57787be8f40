# Study and performance tools: every program here is a target, built by default
# (and so in CI) into bin/.
#   arches_equilibrium_paired   the paired equilibrium study (docs/equilibrium.md)
#   arches_locked_stress_relax  wall loads of each tap settled further (docs/model.md, section 10)
#   arches_pile_memory_table    Pile::memory_usage() over a real run (docs/performance.md, "Memory")
#   arches_analysis_memory      heap of PointAnalysis as frames accumulate (same section)
#   arches_tiled_pile_timing    one cached tiled bench pile timed (A/B of two builds)
#   arches_tap_phase_profile    one tap under callgrind (needs valgrind/callgrind.h); with
#                               -DARCHES_PROFILE_STEP=ON the engine also prints its cycles per phase
add_executable(arches_equilibrium_paired equilibrium_paired.cpp)
arches_program(arches_equilibrium_paired tools)
target_link_libraries(arches_equilibrium_paired PRIVATE CLI11::CLI11)

# arches_locked_stress_relax: the wall loads of each tap's packing settled further (docs/model.md, section 10).
add_executable(arches_locked_stress_relax locked_stress_relax.cpp)
arches_program(arches_locked_stress_relax tools)

add_executable(arches_pile_memory_table perf/pile_memory_table.cpp)
arches_program(arches_pile_memory_table tools)
add_executable(arches_analysis_memory perf/analysis_memory.cpp)
arches_program(arches_analysis_memory tools)
add_executable(arches_tiled_pile_timing perf/tiled_pile_timing.cpp)
target_link_libraries(arches_tiled_pile_timing PRIVATE arches_bench_support)

include(CheckIncludeFileCXX)
check_include_file_cxx(valgrind/callgrind.h ARCHES_HAVE_CALLGRIND_H)
if(ARCHES_HAVE_CALLGRIND_H)
  add_executable(arches_tap_phase_profile perf/tap_phase_profile.cpp)
  target_link_libraries(arches_tap_phase_profile PRIVATE arches_bench_support)
else()
  message(STATUS "arches_tap_phase_profile: not built (needs valgrind/callgrind.h: valgrind)")
endif()
