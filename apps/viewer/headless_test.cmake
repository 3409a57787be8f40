# ctest helper: run the viewer under Xvfb on a large pile (N = 5000 in a box of
# L = 100: it aborted at N >= 650 with ImGui's 16-bit draw lists), a box dropped
# at frame 5, coloured by Tr sigma; write a PNG and judge it with
# arches_viewer_check: not blank, grains drawn, and coloured pixels counted. The
# fresh pile settles only 3 time units in the double engine (most grains are still
# falling; 12 took 32 s unloaded and over 300 s at nice 15 on the loaded machine),
# then 20 frames of 10 steps in the b2World: ~6 s unloaded.
file(REMOVE ${PNG})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x900x24" ${VIEWER} --grains 5000 --box-width 100
    --presettle 3 --frames 20 --steps-per-frame 10 --drop-box-at 5 --colour stress --screenshot ${PNG}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "arches_viewer failed (${rc})")
endif()
execute_process(COMMAND ${CHECK} ${PNG} 100 0.05 0.05 RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the screenshot is blank, shows no grains or too few coloured pixels")
endif()
