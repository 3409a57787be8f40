# ctest helper: install arches to a temporary prefix, build examples/hello_pile and
# examples/hello_field against it with find_package(arches), run them.
# -DBUILD_DIR=... -DSOURCE_DIR=...
set(prefix ${BUILD_DIR}/hello_pile_test/prefix)
set(example_build ${BUILD_DIR}/hello_pile_test/build)
file(REMOVE_RECURSE ${BUILD_DIR}/hello_pile_test)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/hello_pile -B ${example_build}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${example_build} -j2)
run(${example_build}/hello_pile)
set(field_build ${BUILD_DIR}/hello_pile_test/field_build)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/hello_field -B ${field_build}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${field_build} -j2)
run(${field_build}/hello_field)
