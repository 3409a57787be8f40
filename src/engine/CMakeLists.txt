# engine: the pile (grain store, candidate list, force loop, integrator, snapshots,
# save/restore, memory accounting). Box2D's broadphase is private to it.
arches_module(engine SOURCES
  broadphase.cpp
  candidate_list.cpp
  grain_kernel.cpp
  pair_lanes.cpp
  pile.cpp
  pile_def.cpp
  pile_memory.cpp
  pile_snapshot.cpp)
target_link_libraries(arches_engine PRIVATE box2d::box2d)
# pair_lanes.h's lane-generic templates take __m256d by value; they are only ever
# inlined into AVX functions, so GCC's note that their out-of-line ABI differs
# without AVX does not apply.
target_compile_options(arches_engine PRIVATE -Wno-psabi)
