# Demos: ordinary GL 1.x programs, compiled against miniGL's headers only and linked
# with libminigl, each rendering headlessly to PNG. With the tests on, each demo also
# runs once as a smoke test that checks it writes its image.
add_executable(spinning_cube spinning_cube.c)
target_link_libraries(spinning_cube PRIVATE minigl_shared PNG::PNG)

if(MINIGL_BUILD_TESTS)
  set(demo_out ${CMAKE_CURRENT_BINARY_DIR}/output)
  add_test(NAME demo.spinning_cube
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:spinning_cube> -DOUT=${demo_out}/spinning_cube.png
                   -DARGS=3 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_demo.cmake)
  set_tests_properties(demo.spinning_cube PROPERTIES LABELS demo)
endif()

# The textbook algorithms (include/minigl/textbook.h) drawn through miniGL; the images
# in docs/images/textbook_*.png come from these four runs (docs/textbook.md).
add_executable(textbook_demo textbook_demo.c)
target_link_libraries(textbook_demo PRIVATE minigl_shared m)
if(MINIGL_BUILD_TESTS)
  foreach(mode lines circle clipping fill)
    add_test(NAME demo.textbook_${mode}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:textbook_demo> -DOUT=${demo_out}/textbook_${mode}.png
                     -DARGS=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_demo.cmake)
    set_tests_properties(demo.textbook_${mode} PROPERTIES LABELS demo)
  endforeach()
endif()

# Textbook-style GLUT programs (docs/porting.md): each runs in a window or headless
# (MINIGLUT_HEADLESS=1, MINIGLUT_OUTPUT=file.png). With the tests, each is also built on
# the Mesa build of the GLUT layer and the test glut.demo_NAME compares the two images;
# the programs that call GLU are registered disabled until miniGL's GLU is built.
if(MINIGL_BUILD_TESTS AND TARGET miniglut_mesa)
  include(${PROJECT_SOURCE_DIR}/tests/glut/GlutPrograms.cmake)
  mglut_pair(demo_cube SOURCES cube.c NEEDS_GLU LABELS demo)
  # The textbook's two variations on Example 8-1: gluLookAt replaced by glTranslatef
  # ("the result should look exactly the same"), and section 5.2's front faces filled,
  # back faces outlined.
  mglut_pair(demo_cube_translate SOURCES cube_translate.c NEEDS_GLU LABELS demo)
  mglut_pair(demo_cube_polymode SOURCES cube_polymode.c NEEDS_GLU LABELS demo)
  mglut_pair(demo_lit_scene SOURCES lit_scene.c LABELS demo)
  mglut_pair(demo_robot_arm SOURCES robot_arm.c LABELS demo ENV "MINIGLUT_EVENTS=@2 key s|@2 key s|@3 key E")
  mglut_pair(demo_solar_system SOURCES solar_system.c LABELS demo ENV "MINIGLUT_FRAMES=30")
  mglut_pair(demo_blending SOURCES blending.c LABELS demo ENV "MINIGLUT_EVENTS=@2 key t")
  mglut_pair(demo_display_lists SOURCES display_lists.c LABELS demo)
  mglut_pair(demo_aalines SOURCES aalines.c LABELS demo ENV "MINIGLUT_EVENTS=@2 key r")
  # Picking: the click lands on box 5 (the image shows it white; stdout lists the hits).
  mglut_pair(demo_picking SOURCES picking.c NEEDS_GLU LABELS demo ENV "MINIGLUT_EVENTS=@2 click left 200 205")
  mglut_pair(demo_bezier_surface SOURCES bezier_surface.c LABELS demo ENV "MINIGLUT_EVENTS=@2 key +")
  mglut_pair(demo_stroke_text SOURCES stroke_text.c LABELS demo ENV "MINIGLUT_EVENTS=@2 key space")
  mglut_pair(demo_quadrics SOURCES quadrics.c NEEDS_GLU LABELS demo ENV "MINIGLUT_EVENTS=@2 key r")
  mglut_pair(demo_checker SOURCES checker.c NEEDS_GLU LABELS demo)
  mglut_pair(demo_checker_filtered SOURCES checker.c NEEDS_GLU LABELS demo ENV "MINIGLUT_FRAMES=3" "MINIGLUT_EVENTS=@2 key f|@3 key e")
  mglut_pair(demo_fog SOURCES fog.c LABELS demo)
  mglut_pair(demo_stencil_mirror SOURCES stencil_mirror.c LABELS demo ENV "MINIGLUT_EVENTS=@2 key r")
  mglut_pair(demo_fog_modes SOURCES fog.c LABELS demo ENV "MINIGLUT_FRAMES=4" "MINIGLUT_EVENTS=@2 key f|@3 key f|@4 key c")
  mglut_pair(demo_tess_polygon SOURCES tess_polygon.c NEEDS_GLU LABELS demo ENV "MINIGLUT_FRAMES=3" "MINIGLUT_EVENTS=@2 key w|@3 key w")
  mglut_pair(demo_bitmap_text SOURCES bitmap_text.c LABELS demo)
  # miniGL's GLU triangulates the trimmed domain as libGLU does (docs/glu.md): exact
  # filled and as GLU_OUTLINE_PATCH (measured).
  mglut_pair(demo_trimmed_nurbs SOURCES trimmed_nurbs.c NEEDS_GLU LABELS demo MIN_WITHIN1 100)
  mglut_pair(demo_trimmed_nurbs_outline SOURCES trimmed_nurbs.c NEEDS_GLU LABELS demo MIN_WITHIN1 100
             ENV "MINIGLUT_FRAMES=3" "MINIGLUT_EVENTS=@2 key m|@3 key m")
else()
  foreach(demo lit_scene robot_arm solar_system blending display_lists aalines bitmap_text stroke_text fog bezier_surface stencil_mirror)
    add_executable(demo_${demo} ${demo}.c)
    target_link_libraries(demo_${demo} PRIVATE miniglut m)
  endforeach()
  if(TARGET minigl::glu)
    foreach(demo cube cube_translate cube_polymode quadrics tess_polygon checker trimmed_nurbs)
      add_executable(demo_${demo} ${demo}.c)
      target_link_libraries(demo_${demo} PRIVATE miniglut minigl::glu m)
    endforeach()
  endif()
endif()
