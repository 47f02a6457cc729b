# GLUT programs run headless on miniGL's GLUT and on its Mesa build (miniglut_mesa),
# images compared (run_pair.sh, compare_png.py); and GLUT's own behaviour.
include(GlutPrograms.cmake)
# The programs run by add_test write their images here; the scripts make their own
# subdirectories, but api_check and errors would find none if they ran first (both
# api_check tests failed so, together, in a -j2 run: "cannot write .../output/...png").
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# Scripted input: keys (one with shift), a special key, a drag, a menu choice through a
# submenu, a reshape; the timer and idle callbacks animate on the virtual clock.
mglut_pair(interactive SOURCES programs/interactive.c
  ENV "MINIGLUT_FRAMES=12" "MINIGLUT_EVENTS=@2 key g|@3 mods shift|@3 key b|@4 mods none|@4 special LEFT|@5 drag left 120 90 150 60|@7 menu right 2 1|@9 reshape 260 200")

# GLUT's behaviour (argument parsing, queries, menus, callback order), checked by the
# program itself on both builds of the layer.
foreach(variant minigl mesa)
  set(target api_check_${variant})
  add_executable(${target} programs/api_check.c)
  target_link_libraries(${target} PRIVATE $<IF:$<STREQUAL:${variant},minigl>,miniglut,miniglut_mesa>)
  add_test(NAME glut.api_check.${variant} COMMAND ${target})
  set_tests_properties(glut.api_check.${variant} PROPERTIES LABELS glut
    PASS_REGULAR_EXPRESSION "api_check: [0-9]+ checks passed"
    ENVIRONMENT "MINIGLUT_HEADLESS=1;MINIGLUT_FRAMES=6;MINIGLUT_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/output/api_check_${variant}.png;MINIGLUT_EVENTS=key a 3 4|mods shift|key A|mods none|@2 special UP|@2 drag left 5 6 9 6 2|@2 passive 1 2|@3 menu right 2 2 at 9 6|@3 reshape 100 80|@4 key z")
endforeach()

# GLUT_DOUBLE windows have a back buffer that glutSwapBuffers presents, checked by the
# program itself (on freeglut and Mesa's GLX too: glut.double_buffer_freeglut below).
add_executable(double_buffer programs/double_buffer.c)
target_link_libraries(double_buffer PRIVATE miniglut)
add_test(NAME glut.double_buffer COMMAND double_buffer)
set_tests_properties(glut.double_buffer PROPERTIES LABELS glut
  PASS_REGULAR_EXPRESSION "double_buffer: [0-9]+ checks passed" ENVIRONMENT "MINIGLUT_HEADLESS=1;MINIGLUT_FRAMES=2")

# Front-buffer drawing in a GLUT_DOUBLE window shows at glFlush (compared with freeglut on
# Mesa's GLX in glut.real_client, and with the GLFW window in glut.window).
add_executable(front_flush programs/front_flush.c)
target_link_libraries(front_flush PRIVATE miniglut)

# A failing program fails clearly: a GL error left pending is reported, exit status 1.
add_executable(gl_error programs/gl_error.c)
target_link_libraries(gl_error PRIVATE miniglut)
add_test(NAME glut.gl_error_reported
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gl_error> -DEXPECT=GL_INVALID_ENUM.*display callback of window 1
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
add_test(NAME glut.bad_event_reported
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gl_error> "-DEXPECT=MINIGLUT_EVENTS: cannot read .*unknown event"
                 -DEVENTS=jump 3 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
set_tests_properties(glut.gl_error_reported glut.bad_event_reported PROPERTIES LABELS glut)

# Misuse with an error handler that throws (glutInitErrorFunc), glutExit, callbacks that
# destroy their own window or menu: miniGL's GLUT goes on (the fuzzers rely on it).
add_executable(glut_errors programs/errors.cpp)
target_link_libraries(glut_errors PRIVATE miniglut)
add_test(NAME glut.errors COMMAND glut_errors)
set_tests_properties(glut.errors PROPERTIES LABELS glut PASS_REGULAR_EXPRESSION "errors: [0-9]+ checks passed"
  ENVIRONMENT "MINIGLUT_HEADLESS=1;MINIGLUT_FRAMES=10;MINIGLUT_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/output/errors.png")

# Every shape, solid and lit, and wire, against the same program on Mesa.
mglut_pair(shapes SOURCES programs/shapes.c ARGS solid)
add_test(NAME glut.shapes_wire
         COMMAND bash ${MGLUT_TEST_DIR}/run_pair.sh ${Python3_EXECUTABLE} ${MGLUT_TEST_DIR}/compare_png.py
                 ${CMAKE_CURRENT_BINARY_DIR}/output shapes_wire $<TARGET_FILE:shapes> $<TARGET_FILE:shapes_mesa> -- wire)
set_tests_properties(glut.shapes_wire PROPERTIES LABELS glut)

# The real-client check: the same sources built with Debian's freeglut and libGL, run under
# Xvfb (llvmpipe through GLX) and read back by an LD_PRELOAD shim, against miniglut
# headless: +-1 on at least 99.9% of the pixels. Needs Xvfb, freeglut, libGL and libGLU
# (tools/setup.sh installs them); not under the sanitizers, whose runtime must come before
# a preloaded library.
find_program(MGLUT_XVFB Xvfb)
find_library(MGLUT_FREEGLUT glut)
find_library(MGLUT_LIBGL GL)
find_library(MGLUT_LIBGLU GLU)
find_library(MGLUT_LIBX11 X11)
if(MGLUT_XVFB AND MGLUT_FREEGLUT AND MGLUT_LIBGL AND MGLUT_LIBGLU AND MGLUT_LIBX11 AND NOT MINIGL_SANITIZE)
  add_library(readback_shim SHARED real_client/readback_shim.c)
  target_link_libraries(readback_shim PRIVATE ${MGLUT_LIBGL} ${MGLUT_LIBX11} PNG::PNG ${CMAKE_DL_LIBS})
  set(real_client_specs)
  # name, source, miniglut executable (built above or by demos/), window size, argument
  set(real_client_programs
    "shapes_solid|${CMAKE_CURRENT_SOURCE_DIR}/programs/shapes.c|shapes|400x300|solid"
    "shapes_wire|${CMAKE_CURRENT_SOURCE_DIR}/programs/shapes.c|shapes|400x300|wire"
    # what the window shows after a glFlush of front-buffer drawing (the shim's XGetImage)
    "front_flush|${CMAKE_CURRENT_SOURCE_DIR}/programs/front_flush.c|front_flush|160x120|front-flush")
  # The demos, where they are built (not in the fuzz and TSan builds).
  if(MINIGL_BUILD_DEMOS)
    list(APPEND real_client_programs
    "stroke_text|${PROJECT_SOURCE_DIR}/demos/stroke_text.c|demo_stroke_text|480x300|"
    "quadrics|${PROJECT_SOURCE_DIR}/demos/quadrics.c|demo_quadrics|480x300|"
    "checker|${PROJECT_SOURCE_DIR}/demos/checker.c|demo_checker|400x250|"
    "fog|${PROJECT_SOURCE_DIR}/demos/fog.c|demo_fog|400x300|"
    "stencil_mirror|${PROJECT_SOURCE_DIR}/demos/stencil_mirror.c|demo_stencil_mirror|400x300|"
    "tess_polygon|${PROJECT_SOURCE_DIR}/demos/tess_polygon.c|demo_tess_polygon|420x250|"
    "lit_scene|${PROJECT_SOURCE_DIR}/demos/lit_scene.c|demo_lit_scene|480x320|"
    "robot_arm|${PROJECT_SOURCE_DIR}/demos/robot_arm.c|demo_robot_arm|400x400|"
    "display_lists|${PROJECT_SOURCE_DIR}/demos/display_lists.c|demo_display_lists|480x240|"
    "blending|${PROJECT_SOURCE_DIR}/demos/blending.c|demo_blending|300x300|"
    "aalines|${PROJECT_SOURCE_DIR}/demos/aalines.c|demo_aalines|300x300|"
    "bitmap_text|${PROJECT_SOURCE_DIR}/demos/bitmap_text.c|demo_bitmap_text|520x280|")
  endif()
  foreach(entry ${real_client_programs})
    string(REPLACE "|" ";" fields "${entry}")
    list(GET fields 0 name)
    list(GET fields 1 source)
    list(GET fields 2 minigl_target)
    list(GET fields 3 size)
    list(LENGTH fields n)
    set(arg "")
    if(n GREATER 4)
      list(GET fields 4 arg)
    endif()
    string(REGEX REPLACE "_mesa$" "" freeglut_name ${minigl_target})
    if(NOT TARGET freeglut_${freeglut_name})
      add_executable(freeglut_${freeglut_name} ${source})
      target_link_libraries(freeglut_${freeglut_name} PRIVATE ${MGLUT_FREEGLUT} ${MGLUT_LIBGLU} ${MGLUT_LIBGL} m)
    endif()
    list(APPEND real_client_specs "${name}:$<TARGET_FILE:freeglut_${freeglut_name}>:$<TARGET_FILE:${minigl_target}>:${size}:${arg}")
  endforeach()
  add_test(NAME glut.real_client
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_client/run_real_client.sh ${Python3_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/compare_png.py $<TARGET_FILE:readback_shim>
                   ${CMAKE_CURRENT_BINARY_DIR}/output/real_client ${real_client_specs})
  set_tests_properties(glut.real_client PROPERTIES LABELS glut)
  add_executable(freeglut_double_buffer programs/double_buffer.c)
  target_link_libraries(freeglut_double_buffer PRIVATE ${MGLUT_FREEGLUT} ${MGLUT_LIBGL})
  add_test(NAME glut.double_buffer_freeglut
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_client/run_self_check.sh
                   ${CMAKE_CURRENT_BINARY_DIR}/output/double_buffer_freeglut $<TARGET_FILE:freeglut_double_buffer> mesa-glx)
  set_tests_properties(glut.double_buffer_freeglut PROPERTIES LABELS glut
    PASS_REGULAR_EXPRESSION "double_buffer: [0-9]+ checks passed")
else()
  message(STATUS "glut.real_client: not registered (needs Xvfb, freeglut, libGL, libGLU; not with MINIGL_SANITIZE)")
endif()

# The window test: miniglut's windowed backend under Xvfb (double buffered with scripted
# keys, single buffered, a subwindow with a drag and a menu choice): the window shows
# exactly miniGL's framebuffer. It runs two of the demos, so only where they are built.
if(MGLUT_XVFB AND MINIGLUT_WINDOWED_BACKEND AND MINIGL_BUILD_DEMOS)
  add_test(NAME glut.window
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_client/window_test.sh ${Python3_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/compare_png.py ${CMAKE_CURRENT_BINARY_DIR}/output/window
                   "robot_arm:$<TARGET_FILE:demo_robot_arm>:4:@2 key s|@3 key e"
                   "blending:$<TARGET_FILE:demo_blending>:2:@2 key t"
                   "interactive:$<TARGET_FILE:interactive>:6:@2 key g|@3 drag left 120 90 150 60|@4 menu right 2 1"
                   "front_flush:$<TARGET_FILE:front_flush>:1:")
  set_tests_properties(glut.window PROPERTIES LABELS glut)
else()
  message(STATUS "glut.window: not registered (needs Xvfb, GLFW and the demos)")
endif()

# The bitmap fonts' glyphs against freeglut's tables (Debian's libglut exports them).
if(MGLUT_FREEGLUT)
  add_executable(check_fonts programs/check_fonts.cpp)
  target_include_directories(check_fonts PRIVATE ${PROJECT_BINARY_DIR}/src/glut ${PROJECT_SOURCE_DIR}/src/glut)
  target_link_libraries(check_fonts PRIVATE miniglut ${CMAKE_DL_LIBS})
  target_compile_definitions(check_fonts PRIVATE FREEGLUT_LIBRARY="${MGLUT_FREEGLUT}")
  add_dependencies(check_fonts miniglut)
  add_test(NAME glut.fonts COMMAND check_fonts)
  set_tests_properties(glut.fonts PROPERTIES LABELS glut ENVIRONMENT MINIGLUT_HEADLESS=1)
endif()
