# model: the contact law and its kinematics, a configuration and its chronology types,
# the box motion, and the measures of one configuration (packing fraction, bond
# order, wall loads, fabric, stress, pile depth).
arches_module(model SOURCES
  bond_order.cpp
  chronology.cpp
  configuration.cpp
  fabric.cpp
  law_table.cpp
  packing_fraction.cpp
  pile_depth.cpp
  portable_trigonometry.cpp
  stress.cpp
  wall_loads.cpp)
