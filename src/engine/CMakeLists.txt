# engine: the pile (grain store, candidate list, force loop, integrator, snapshots,
# save/restore, memory accounting). Box2D's broadphase is private to it.
arches_module(engine SOURCES
  broadphase.cpp
  candidate_list.cpp
  pile.cpp
  pile_def.cpp
  pile_memory.cpp
  pile_snapshot.cpp)
target_link_libraries(arches_engine PRIVATE box2d::box2d)
