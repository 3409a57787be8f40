# scene: builders of piles (dilute deposition, tiling, an external start placed and
# checked, the rest loop, head-on collisions).
arches_module(scene SOURCES
  collision.cpp
  deposition.cpp
  placement.cpp
  rest.cpp
  start_validation.cpp
  tiling.cpp)
