# The `arches` command line: one cmd_*.cpp per sub-command.
add_executable(arches_cli
  cmd_analyze.cpp
  cmd_deposit.cpp
  cmd_export.cpp
  cmd_merge.cpp
  cmd_model.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_status.cpp
  cmd_validate.cpp
  main.cpp)
set_target_properties(arches_cli PROPERTIES OUTPUT_NAME arches)
arches_program(arches_cli apps)
target_link_libraries(arches_cli PRIVATE CLI11::CLI11)
# `arches report` finds tools/report/make_report.py in this source tree or, installed, in share/arches/report.
target_compile_definitions(arches_cli PRIVATE ARCHES_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ARCHES_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}")
