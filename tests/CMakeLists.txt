# Test suite: Catch2 v2 executables registered with CTest.
#   harness/  the miniGL-versus-Mesa comparison harness (a library, also used by tools/)
#   scenes/   GL scenes written once and compiled twice, against miniGL's and Mesa's headers
#   render/   agreement tests against Mesa rendered in the same run
#   api/      errors, state queries, contexts, OSMesa, linking both libraries
#   install/  the installed package used through pkg-config and find_package
#   textbook/ the textbook algorithms (include/minigl/textbook.h) and their worked examples
find_package(Catch2 REQUIRED)
include(Catch)
foreach(dir harness scenes render api install textbook)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
