# scene: builders of piles (dilute deposition, tiling, an external start placed and
# checked, the rest loop, head-on collisions), and the grain-size distributions.
arches_module(scene SOURCES
  collision.cpp
  deposition.cpp
  placement.cpp
  rest.cpp
  size_distribution.cpp
  start_validation.cpp
  tiling.cpp)
