# ctest helper for the viewer's controls that run headless, on the two-frame file
# of arches_viewer_test_frames (a 5 x 3 block of grains at the left of a box of
# L = 20 in frame 0, tap 7; at the right in frame 1, tap 9), in a 1200 x 800
# window. The pile's screen rectangle is x in [320, 1190], y in [10, 790] px; the
# fitted view (width-limited) has 41.4 px per d with the world point (10, 1.75) at
# (755, 400): the left block covers x 361-569 px, the right one 941-1149, both
# y 348-472. Checks:
#   1. --frame beyond the file: one line naming --frame, the value and [0, 1].
#   2. --frame 0 / --frame 1: the block drawn where that frame has it (and not in the
#      other place); the tap number printed.
#   3. --zoom 4 --center 17,1.5: the middle of the view is inside the right block
#      (filled), where the unzoomed frame 1 shows the empty gap.
#   4. a scripted mouse drag (--drag-at 0 --drag-from 3,2.5 --drag-to 10,8, the top
#      middle grain of the left block) with the pile stepping: after 2 time units
#      the grain is drawn at (10, 8), i.e. (755, 234) px with --center 10,4.
set(FRAMES ${WORK}/frames.bin)
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${WRITE_FRAMES} ${FRAMES} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "arches_viewer_test_frames failed (${rc})")
endif()

# 1. Bad input, before any window is opened.
execute_process(COMMAND ${VIEWER} --load ${FRAMES} --frame 5 RESULT_VARIABLE rc ERROR_VARIABLE err)
message("--frame 5: ${err}")
if(rc EQUAL 0 OR NOT err MATCHES "invalid --frame = 5: expected a frame index in \\[0, 1\\]")
  message(FATAL_ERROR "--frame 5 of a two-frame file was not refused with the option, value and range")
endif()

# Runs the viewer under Xvfb with ARGN and writes ${png}; `expect` must be in its output.
function(run_viewer png expect)
  execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x900x24" ${VIEWER} --load ${FRAMES} --size 1200
      --colour arches --screenshot ${png} ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arches_viewer ${ARGN} failed (${rc})")
  endif()
  if(NOT out MATCHES "${expect}")
    message(FATAL_ERROR "arches_viewer ${ARGN}: '${expect}' not in its output")
  endif()
endfunction()

# Foreground fraction of [x0, x1) x [y0, y1) in ${png} within [lo, hi].
function(check_region png what x0 y0 x1 y1 lo hi)
  execute_process(COMMAND ${CHECK_REGION} ${png} ${x0} ${y0} ${x1} ${y1} ${lo} ${hi}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${what}: ${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: wrong foreground fraction")
  endif()
endfunction()

set(LEFT 380 360 550 460)
set(RIGHT 960 360 1130 460)
set(MIDDLE 655 300 855 500)

# 2. Frames 0 and 1 (a few sub-steps: the blocks do not move visibly).
run_viewer(${WORK}/frame0.png "frame 0 of 2: tap 7, Gamma = 2.5" --frame 0 --frames 2 --steps-per-frame 10)
check_region(${WORK}/frame0.png "frame 0, left block" ${LEFT} 0.5 1.0)
check_region(${WORK}/frame0.png "frame 0, right empty" ${RIGHT} 0.0 0.05)
run_viewer(${WORK}/frame1.png "frame 1 of 2: tap 9, Gamma = 3" --frame 1 --frames 2 --steps-per-frame 10)
check_region(${WORK}/frame1.png "frame 1, left empty" ${LEFT} 0.0 0.05)
check_region(${WORK}/frame1.png "frame 1, right block" ${RIGHT} 0.5 1.0)
check_region(${WORK}/frame1.png "frame 1, middle empty" ${MIDDLE} 0.0 0.05)

# 2b. The same frame on the fast path (--path field): GrainField::add_configuration in a
# container of the frame's width, the block where the file has it.
run_viewer(${WORK}/field1.png "path field, N = 15," --path field --frame 1 --frames 2 --steps-per-frame 10)
check_region(${WORK}/field1.png "field, frame 1, left empty" ${LEFT} 0.0 0.05)
check_region(${WORK}/field1.png "field, frame 1, right block" ${RIGHT} 0.5 1.0)

# 3. Scripted zoom about a point of the right block.
run_viewer(${WORK}/zoom.png "tap 9" --frame 1 --frames 2 --steps-per-frame 10 --zoom 4 --center 17,1.5)
check_region(${WORK}/zoom.png "zoom 4 at (17, 1.5), middle inside the block" ${MIDDLE} 0.5 1.0)

# 4. Scripted drag while stepping: 40 frames of 500 sub-steps of the paper's dt, 2 time units (the
# joint's target moves at 5 d per time unit: 8.6 d in 1.7).
run_viewer(${WORK}/drag.png "tap 7" --frame 0 --frames 40 --steps-per-frame 500 --center 10,4
    --drag-at 0 --drag-from 3,2.5 --drag-to 10,8)
check_region(${WORK}/drag.png "dragged grain at (10, 8)" 743 222 767 246 0.8 1.0)
