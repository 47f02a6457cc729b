# Tests of the textbook algorithms (include/minigl/textbook.h): the worked examples of
# the course text reproduced exactly, properties of each algorithm, and the algorithms
# set beside what GL rasterizes, miniGL and Mesa both rendered in the same run.
#
# The test sources see only <minigl/textbook.h> (no GL header); the scenes are compiled
# twice by mgl_add_scenes, against miniGL's and Mesa's GL headers.
add_executable(textbook_tests
  $<TARGET_OBJECTS:mgl_catch_main>
  lines_test.cpp
  viewing_test.cpp
  fill_test.cpp
  gl_test.cpp)
# Both compilations of the textbook scenes, once, for every program that renders them.
add_library(mgl_textbook_scenes INTERFACE)
mgl_add_scenes(mgl_textbook_scenes textbook_scenes.cpp)
target_link_libraries(textbook_tests PRIVATE mgl_textbook_scenes)
target_include_directories(textbook_tests PRIVATE ${PROJECT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(textbook_tests PRIVATE mgl_harness $<LINK_ONLY:minigl_static> Catch2::Catch2)
catch_discover_tests(textbook_tests TEST_PREFIX "textbook: ")
