# core: error types and messages, the FNV-1a hash, deterministic random numbers.
arches_module(core SOURCES errors.cpp)
target_compile_definitions(arches_core PUBLIC ARCHES_VERSION="${PROJECT_VERSION}")
target_link_libraries(arches_core PUBLIC Threads::Threads)
