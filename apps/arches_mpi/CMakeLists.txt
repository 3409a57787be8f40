# arches_mpi: the sweep over MPI ranks (main.cpp). Only built if an MPI C library
# is found (Debian: libopenmpi-dev openmpi-bin); the arches library and the
# `arches` CLI never link MPI.
# FindMPI's C component needs the C language (for its test program only; every
# source here is C++ and calls the C API, so no C++ bindings are needed).
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI COMPONENTS C QUIET)
endif()
if(NOT MPI_C_FOUND)
  message(STATUS "arches_mpi: not built (needs an MPI C library: libopenmpi-dev openmpi-bin)")
  return()
endif()
add_executable(arches_mpi main.cpp mpi_run.cpp mpi_collective.cpp point_dispatch.cpp rank_directories.cpp
  # the analysis options of `arches run` (add_analysis_options), not a copy of them
  ${CMAKE_SOURCE_DIR}/apps/arches/cmd_analyze.cpp)
target_include_directories(arches_mpi PRIVATE ${CMAKE_SOURCE_DIR}/apps/arches)
arches_program(arches_mpi apps)
target_link_libraries(arches_mpi PRIVATE CLI11::CLI11 MPI::MPI_C Threads::Threads)
# mpi.h included from C++ would declare the deprecated C++ bindings (libmpi_cxx): the C API only.
target_compile_definitions(arches_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

# `mpirun -n 2` on this machine: the merged directory must equal `arches run
# --jobs 1` byte for byte (tests/cli/mpi_sweep_test.sh).
if(BUILD_TESTING AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi_sweep_two_ranks
    COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/mpi_sweep_test.sh $<TARGET_FILE:arches_mpi>
      $<TARGET_FILE:arches_cli> ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_test)
  set_tests_properties(mpi_sweep_two_ranks PROPERTIES TIMEOUT 300 LABELS "cli;slow")
endif()
