# Every report published under docs/results/ (tools/publish_results.py) must
# regenerate byte for byte from its committed inputs with this build's
# `arches report`: the figures and verdicts in the repository are the ones its
# analysis files give, not hand-edited or stale.  One test per published
# directory, found at configure time, plus the 20 MB budget of each.
file(GLOB _arches_published "${CMAKE_SOURCE_DIR}/docs/results/*/report_inputs.txt")
foreach(_inputs IN LISTS _arches_published)
  get_filename_component(_dir "${_inputs}" DIRECTORY)
  get_filename_component(_name "${_dir}" NAME)
  add_test(NAME committed_report_${_name}
    COMMAND ${ARCHES_REPORT_PYTHON} tools/publish_results.py --arches $<TARGET_FILE:arches_cli> --check ${_dir}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  add_test(NAME committed_report_${_name}_size
    COMMAND ${ARCHES_REPORT_PYTHON} tools/publish_results.py --check-size ${_dir} --max-mb 20
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(committed_report_${_name} committed_report_${_name}_size PROPERTIES
    LABELS "report;cli" TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endforeach()

# docs/img/size_mix.png (docs/model.md section 1a, the README) from the published
# monodisperse and bidisperse analyses it is drawn from.
add_test(NAME committed_size_mix_figure
  COMMAND ${ARCHES_REPORT_PYTHON} tools/report/size_mix_figure.py
    --mono docs/results/paper/n512 docs/results/paper/n2048
    --mix docs/results/bidisperse_n512 docs/results/bidisperse_n2048/n2048
    --check docs/img/size_mix.png
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(committed_size_mix_figure PROPERTIES
  LABELS "report;cli" TIMEOUT 300 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
