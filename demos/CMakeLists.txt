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
