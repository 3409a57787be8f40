# box2d: a granular pile inside an application's b2World (the only module with Box2D
# types in its public headers).
arches_module(box2d SOURCES
  contact_geometry.cpp
  contact_registry.cpp
  emitter.cpp
  fixture_coupling.cpp
  fixture_geometry.cpp
  game_loop.cpp
  grain_field.cpp
  grain_scalars.cpp
  granular_pile.cpp
  world_sentinel.cpp
  presets.cpp)
target_link_libraries(arches_box2d PUBLIC box2d::box2d)
