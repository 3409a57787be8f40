# ctest helper for --path field (the fast path, field_scene.h) under Xvfb, on a
# fresh pile of N = 5000 grains (L = 12.39 N/512 = 121 d, settled 10 time units in
# the field with the game preset: ~1 s unloaded). MODE selects the check:
#   screenshot: 20 frames of 1/60 s of 5 cm grains (25 steps), a box dropped at
#     frame 5, coloured by Tr sigma; the PNG judged by arches_viewer_check as the
#     pile path's (not blank, grains drawn, coloured pixels); the read-out's path
#     and N printed; and the option errors (before any window): --grains 0,
#     --load of a missing file and --steps-per-frame 0, each named with its value
#     and what is allowed.
#   tap: twin runs from the same start, one tapped (--tap-at 10 --gamma 6), both
#     stopped 3 frames (0.69 time units) after the tap starts; the tapped pile's
#     mean height must be above the untapped one's by more than 0.004 d. The
#     settled pile still breathes (its mean z swings ~0.015 d over ~2 time units),
#     hence the twin rather than a before/after; measured +0.011 d.
#   drag: a scripted drag (--drag-at 2) of the bottom-left grain: while held it is
#     a b2Body disk, out of the field, so the last frame reads N = 4999.
function(run_field out_var)
  execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x900x24" ${VIEWER} --path field --grains 5000 ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arches_viewer --path field ${ARGN} failed (${rc})")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# The read-out's "mean z = Z d" of a run's output.
function(mean_z out text)
  if(NOT text MATCHES "path field, N = 5000, law game, 25 steps/frame, t = [0-9.]+, mean z = ([0-9.]+) d")
    message(FATAL_ERROR "no 'path field, N = 5000, law game, ... mean z' read-out in the output")
  endif()
  set(${out} ${CMAKE_MATCH_1} PARENT_SCOPE)
endfunction()

# An option refused with its name, value and range (no display needed).
function(refused what expect)
  execute_process(COMMAND ${VIEWER} --path field ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  message("${what}: ${err}")
  if(rc EQUAL 0 OR NOT err MATCHES "${expect}")
    message(FATAL_ERROR "${what} was not refused with '${expect}'")
  endif()
endfunction()

if(MODE STREQUAL "screenshot")
  refused("--grains 0" "invalid --grains = 0: expected N >= 1 \\(--path field\\)" --grains 0)
  refused("--load" "x.bin" --load x.bin)  # no such file: named (the loaded frame: headless_controls_test.cmake)
  refused("--steps-per-frame 0" "invalid --steps-per-frame = 0: expected a whole number >= 1" --steps-per-frame 0)
  file(REMOVE ${PNG})
  run_field(out --frames 20 --drop-box-at 5 --colour stress --screenshot ${PNG})
  mean_z(z "${out}")
  execute_process(COMMAND ${CHECK} ${PNG} 100 0.05 0.05 RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the field screenshot is blank, shows no grains or too few coloured pixels")
  endif()
elseif(MODE STREQUAL "tap")
  run_field(tapped --frames 13 --tap-at 10 --gamma 6 --colour speed)
  run_field(still --frames 13 --gamma 6 --colour speed)
  mean_z(z_tapped "${tapped}")
  mean_z(z_still "${still}")
  # cmake's math is integer-only: the read-out has 5 decimals, so compare in 1e-5 d
  string(REGEX REPLACE "\\." "" a "${z_tapped}")
  string(REGEX REPLACE "\\." "" b "${z_still}")
  math(EXPR lift "${a} - ${b}")
  message("mean z tapped ${z_tapped} d, untapped ${z_still} d: lift ${lift} x 1e-5 d (expected > 400)")
  if(NOT lift GREATER 400)
    message(FATAL_ERROR "the tap did not lift the field pile (mean z ${z_tapped} d against ${z_still} d untapped)")
  endif()
elseif(MODE STREQUAL "drag")
  run_field(out --frames 6 --drag-at 2 --drag-from 0.55,0.5 --drag-to 0.55,2 --colour speed)
  if(NOT out MATCHES "path field, N = 4999,")
    message(FATAL_ERROR "the dragged grain is not out of the field (expected N = 4999 while held)")
  endif()
else()
  message(FATAL_ERROR "MODE = ${MODE}: expected screenshot, tap or drag")
endif()
