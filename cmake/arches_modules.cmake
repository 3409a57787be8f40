# The module table (cmake/modules.txt) turned into targets.
#
# arches_module(NAME SOURCES ...) makes the library arches_<NAME> of a module:
# its public include root src/<NAME>/include, PUBLIC links to the modules the
# table lists for it. A target therefore compiles with its own root and the roots
# of the modules it reaches, nothing more, so an include of a module above (or
# beside) it does not compile. tools/check_layers.py reads the same table.

set(ARCHES_MODULE_TABLE ${CMAKE_SOURCE_DIR}/cmake/modules.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARCHES_MODULE_TABLE})
file(STRINGS ${ARCHES_MODULE_TABLE} _arches_rows)
set(ARCHES_ROWS "")
foreach(_row IN LISTS _arches_rows)
  string(REGEX REPLACE "#.*$" "" _row "${_row}")
  string(STRIP "${_row}" _row)
  if(_row STREQUAL "")
    continue()
  endif()
  string(REGEX REPLACE "[ \t]+" ";" _fields "${_row}")
  list(POP_FRONT _fields _name _folder)
  list(APPEND ARCHES_ROWS ${_name})
  set(ARCHES_ROW_${_name}_FOLDER ${_folder})
  set(ARCHES_ROW_${_name}_LINKS ${_fields})
endforeach()
# The library modules, bottom up (the rows whose folder is src/<name>).
set(ARCHES_LIBRARY_MODULES "")
foreach(_name IN LISTS ARCHES_ROWS)
  if(ARCHES_ROW_${_name}_FOLDER STREQUAL "src/${_name}")
    list(APPEND ARCHES_LIBRARY_MODULES ${_name})
  endif()
endforeach()

# Every row reached from `rows` through the table, the rows themselves included.
function(arches_reach out)
  set(todo ${ARGN})
  set(seen "")
  while(todo)
    list(POP_FRONT todo r)
    if(r IN_LIST seen)
      continue()
    endif()
    if(NOT DEFINED ARCHES_ROW_${r}_FOLDER)
      message(FATAL_ERROR "cmake/modules.txt: '${r}' is linked but has no row")
    endif()
    list(APPEND seen ${r})
    list(APPEND todo ${ARCHES_ROW_${r}_LINKS})
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# The library targets a row links (its links that are library modules).
function(arches_row_libraries out row)
  set(libs "")
  foreach(l IN LISTS ARCHES_ROW_${row}_LINKS)
    if(l IN_LIST ARCHES_LIBRARY_MODULES)
      list(APPEND libs arches_${l})
    endif()
  endforeach()
  set(${out} ${libs} PARENT_SCOPE)
endfunction()

function(arches_module name)
  cmake_parse_arguments(M "" "" "SOURCES" ${ARGN})
  if(NOT name IN_LIST ARCHES_LIBRARY_MODULES)
    message(FATAL_ERROR "arches_module(${name}): no row src/${name} in cmake/modules.txt")
  endif()
  add_library(arches_${name} ${M_SOURCES})
  add_library(arches::${name} ALIAS arches_${name})
  target_include_directories(arches_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src/${name}/include> $<INSTALL_INTERFACE:include>)
  arches_row_libraries(libs ${name})
  target_link_libraries(arches_${name} PUBLIC ${libs})
  set_property(GLOBAL APPEND PROPERTY ARCHES_INSTALLED_TARGETS arches_${name})
endfunction()

# A program (apps, bench, tools): links the libraries of its row.
function(arches_program target row)
  arches_row_libraries(libs ${row})
  target_link_libraries(${target} PRIVATE ${libs})
endfunction()
