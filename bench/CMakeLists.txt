# arches_bench: throughput of the engine against LAMMPS, measured in the same run
# (docs/performance.md). bench_support (the cached settled and tiled piles, the
# timers) is shared with the performance tools (tools/perf).
add_library(arches_bench_support STATIC machine.cpp our_pile_bench.cpp)
target_include_directories(arches_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arches_bench_support PUBLIC arches_run)
add_executable(arches_bench bench_main.cpp lammps_bench.cpp)
target_link_libraries(arches_bench PRIVATE arches_bench_support CLI11::CLI11)
target_compile_definitions(arches_bench PRIVATE ARCHES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# arches_realtime_bench: ms per display frame and tau/s of the b2World embedding, the
# PreSolve path and the GrainField fast path (docs/embedding.md, "Real time"). Timings only; no test runs it.
add_executable(arches_realtime_bench realtime_bench.cpp realtime_field.cpp realtime_pile.cpp)
arches_program(arches_realtime_bench bench)
target_link_libraries(arches_realtime_bench PRIVATE arches_bench_support CLI11::CLI11)
