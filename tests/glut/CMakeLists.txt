# GLUT programs run headless on miniGL's GLUT and on its Mesa build (miniglut_mesa),
# images compared (run_pair.sh, compare_png.py); and GLUT's own behaviour.
include(GlutPrograms.cmake)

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

# Every shape, solid and lit, and wire, against the same program on Mesa.
mglut_pair(shapes SOURCES programs/shapes.c ARGS solid)
add_test(NAME glut.shapes_wire
         COMMAND bash ${MGLUT_TEST_DIR}/run_pair.sh ${Python3_EXECUTABLE} ${MGLUT_TEST_DIR}/compare_png.py
                 ${CMAKE_CURRENT_BINARY_DIR}/output shapes_wire $<TARGET_FILE:shapes> $<TARGET_FILE:shapes_mesa> -- wire)
set_tests_properties(glut.shapes_wire PROPERTIES LABELS glut)
