# Test suite: Catch2 v2 executables registered with CTest.
#   harness/  the miniGL-versus-Mesa comparison harness (a library, also used by tools/)
#   scenes/   GL scenes written once and compiled twice, against miniGL's and Mesa's headers
#   render/   agreement tests against Mesa rendered in the same run
#   api/      errors, state queries, contexts, OSMesa, linking both libraries
#   texture/  texture objects, parameters, images and their errors against Mesa
#   install/  the installed package used through pkg-config and find_package
#   textbook/ the textbook algorithms (include/minigl/textbook.h) and their worked examples
#   glut/     GLUT programs run headless through miniGL's GLUT and its Mesa build, compared
find_package(Catch2 REQUIRED)
include(Catch)

# Catch2's main is large and slow to build, and identical for every test program: one
# object library serves them all. It needs no sanitizer instrumentation (the code under
# test is instrumented in its own objects), and GCC 12 warns about libstdc++'s <regex>
# inside it (-Wmaybe-uninitialized, a false positive in a system header).
add_library(mgl_catch_main OBJECT catch_main.cpp)
target_link_libraries(mgl_catch_main PUBLIC Catch2::Catch2)
target_compile_options(mgl_catch_main PRIVATE -Wno-maybe-uninitialized)
if(MINIGL_SANITIZE OR MINIGL_TSAN)
  # Under TSan it took 92 s of a core instrumented; it runs on the main thread only.
  target_compile_options(mgl_catch_main PRIVATE -fno-sanitize=all -O1)
endif()
# The tests' own code (scenes, harness, comparisons) is compiled at -O1 whatever the build
# type: the library under test keeps its own flags, GCC's -O1 computes the same floats as
# -O3 here (no fast-math, -ffp-contract=off), and compiling the suite is most of CI's time.
add_compile_options(-O1)

# Catch2's single header is 17,000 lines that every test unit parsed again (1.0 s of a
# core each at -O1, 45 units): it is precompiled once, here, and every Catch2 program
# below (those that link mgl_catch_main) reuses it. GCC takes a precompiled header only
# where it was made with the user's settings (-Winvalid-pch says when not): -fPIE as for
# executables, and the same -O and -g, which all test units share. With ccache as the
# compiler launcher the units that use it are compiled, not cached (ccache needs
# sloppiness=pch_defines,time_macros to cache them).
add_library(mgl_catch_pch OBJECT catch_pch.cpp)
set_target_properties(mgl_catch_pch PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_compile_options(mgl_catch_pch PRIVATE -fPIE)
target_link_libraries(mgl_catch_pch PRIVATE Catch2::Catch2)
target_precompile_headers(mgl_catch_pch PRIVATE <catch2/catch.hpp>)

set(MGL_TEST_DIRS harness scenes render api texture install textbook glu glut reliability fuzz mesh)
foreach(dir ${MGL_TEST_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
foreach(dir ${MGL_TEST_DIRS})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    continue()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    get_target_property(sources ${t} SOURCES)
    if(type STREQUAL "EXECUTABLE" AND "$<TARGET_OBJECTS:mgl_catch_main>" IN_LIST sources)
      target_precompile_headers(${t} REUSE_FROM mgl_catch_pch)
    endif()
  endforeach()
endforeach()
