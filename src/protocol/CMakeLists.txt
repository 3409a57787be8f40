# protocol: one Gamma point's taps (PointRunner), mechanical equilibrium, chain ids, shards.
arches_module(protocol SOURCES
  chain.cpp
  equilibrium.cpp
  point_runner.cpp
  shard.cpp)
