# arches_viewer: GLFW + Dear ImGui + OpenGL, all from Debian (libglfw3-dev,
# libimgui-dev, libgl-dev). Debian's libimgui-dev ships a static libimgui.a that
# already contains the GLFW and OpenGL2/3 back-ends, found through pkg-config
# (imgui.pc, which also pulls stb for stb_image_write). Skipped, with a message,
# if any piece is missing.
find_package(PkgConfig QUIET)
find_package(OpenGL QUIET)
find_package(glfw3 3.3 QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
endif()
if(NOT (OpenGL_FOUND AND glfw3_FOUND AND IMGUI_FOUND))
  message(STATUS "arches_viewer: not built (needs OpenGL, glfw3 and pkg-config imgui: libgl-dev libglfw3-dev libimgui-dev)")
  return()
endif()
# It draws the analysis (supports, arches, per-grain stress) over an embedded pile.
add_executable(arches_viewer main.cpp demo_scene.cpp field_scene.cpp gl_batch.cpp law_controls.cpp live_scene.cpp
  mouse_controls.cpp mouse_drag.cpp pile_view.cpp saved_frames.cpp screenshot.cpp view_transform.cpp)
arches_program(arches_viewer apps)
target_link_libraries(arches_viewer PRIVATE CLI11::CLI11 PkgConfig::IMGUI glfw OpenGL::GL)
add_executable(arches_viewer_check check_screenshot.cpp)
target_link_libraries(arches_viewer_check PRIVATE PkgConfig::IMGUI)  # imgui.pc brings stb (stb_image)

# The world-to-screen transform (zoom about the cursor, pan, reset), the law
# choices and the fast path's scene (field_scene_test.cpp): no window needed (the
# scene's drawing code is linked, with OpenGL, but not called).
find_package(GTest QUIET)
if(BUILD_TESTING AND GTest_FOUND)
  add_executable(arches_viewer_unit_tests view_transform_test.cpp view_transform.cpp law_choice_test.cpp
    law_controls.cpp field_scene_test.cpp field_scene.cpp live_scene.cpp mouse_drag.cpp pile_view.cpp gl_batch.cpp)
  arches_program(arches_viewer_unit_tests apps)
  target_link_libraries(arches_viewer_unit_tests PRIVATE PkgConfig::IMGUI OpenGL::GL GTest::gtest GTest::gtest_main)
  add_test(NAME viewer_unit_tests COMMAND arches_viewer_unit_tests)
  set_tests_properties(viewer_unit_tests PROPERTIES LABELS "unit")
endif()

# Headless test: a real window under Xvfb, a scenario run for some frames (a box
# dropped into the pile), a PNG written and judged not blank and showing grains.
find_program(XVFB_RUN xvfb-run)
if(BUILD_TESTING AND XVFB_RUN)
  add_test(NAME viewer_headless_screenshot
    COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DVIEWER=$<TARGET_FILE:arches_viewer>
      -DCHECK=$<TARGET_FILE:arches_viewer_check> -DPNG=${CMAKE_CURRENT_BINARY_DIR}/viewer_test.png
      -P ${CMAKE_CURRENT_SOURCE_DIR}/headless_test.cmake)
  set_tests_properties(viewer_headless_screenshot PROPERTIES TIMEOUT 300 LABELS "cli;slow")
endif()

# Headless tests of --path field (headless_field_test.cmake): a screenshot of
# N = 5000 judged as above, the option errors, a tap that lifts the pile, and a
# scripted grain drag.
if(BUILD_TESTING AND XVFB_RUN)
  foreach(mode screenshot tap drag)
    add_test(NAME viewer_field_${mode}
      COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DVIEWER=$<TARGET_FILE:arches_viewer>
        -DCHECK=$<TARGET_FILE:arches_viewer_check> -DPNG=${CMAKE_CURRENT_BINARY_DIR}/viewer_field_test.png -DMODE=${mode}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/headless_field_test.cmake)
    set_tests_properties(viewer_field_${mode} PROPERTIES TIMEOUT 300 LABELS "cli;slow")
  endforeach()
endif()

# Headless test of the controls (headless_controls_test.cmake): --frame on a file
# the test writes (and its range error), a scripted zoom and a scripted mouse drag,
# judged by the foreground fraction of rectangles of the screenshots.
if(BUILD_TESTING AND XVFB_RUN)
  add_executable(arches_viewer_test_frames write_test_frames.cpp)
  arches_program(arches_viewer_test_frames apps)
  add_executable(arches_viewer_check_region check_region.cpp)
  target_link_libraries(arches_viewer_check_region PRIVATE PkgConfig::IMGUI)
  add_test(NAME viewer_headless_controls
    COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DVIEWER=$<TARGET_FILE:arches_viewer>
      -DWRITE_FRAMES=$<TARGET_FILE:arches_viewer_test_frames> -DCHECK_REGION=$<TARGET_FILE:arches_viewer_check_region>
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/controls_test -P ${CMAKE_CURRENT_SOURCE_DIR}/headless_controls_test.cmake)
  set_tests_properties(viewer_headless_controls PROPERTIES TIMEOUT 300 LABELS "cli;slow")
endif()
