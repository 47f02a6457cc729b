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
