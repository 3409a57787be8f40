# The library, one target per module (cmake/modules.txt), bottom up.
foreach(module IN LISTS ARCHES_LIBRARY_MODULES)
  add_subdirectory(${module})
endforeach()
