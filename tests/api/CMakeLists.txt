# API tests: GL errors, state queries, matrices, the context API, the OSMesa API and
# robustness. Most are differential: the diff_*.cpp sequences are compiled twice
# (miniGL's headers / Mesa's, by mgl_add_scenes from tests/harness) and run on both
# libraries in one process; the driver compares every error code and queried value.
# context_api_test.cpp and spec_test.cpp use miniGL alone (its own API; the GL 1.5
# minimums and the calls Mesa crashes on); two_libraries_test.cpp draws the same scenes
# through both libraries. The figures: api_tests "[summary]" prints every sequence's.
find_package(Threads REQUIRED)

# The differential driver sees no GL header: the log of a sequence (api_log.cpp), and the
# test cases that compare every registered sequence's two logs (differential_test.cpp).
# Compiled once for every program that runs sequences (api_tests, texture_tests, and
# reliability_tests, which has its own driver and takes the log alone).
add_library(mgl_api_log OBJECT api_log.cpp)
add_library(mgl_differential_driver OBJECT differential_test.cpp)
target_link_libraries(mgl_differential_driver PRIVATE Catch2::Catch2)
# Linked into programs only: compiled as they are (-fPIE), it takes Catch2's precompiled
# header (tests/CMakeLists.txt).
set_target_properties(mgl_differential_driver PROPERTIES POSITION_INDEPENDENT_CODE OFF)
target_compile_options(mgl_differential_driver PRIVATE -fPIE)
target_precompile_headers(mgl_differential_driver REUSE_FROM mgl_catch_pch)

add_executable(api_tests
  $<TARGET_OBJECTS:mgl_catch_main>
  $<TARGET_OBJECTS:mgl_api_log>
  $<TARGET_OBJECTS:mgl_differential_driver>
  context_api_test.cpp
  two_libraries_test.cpp
  extensions_test.cpp
  spec_test.cpp)
mgl_add_scenes(api_tests diff_errors.cpp diff_state.cpp diff_osmesa.cpp diff_robustness.cpp diff_table.cpp
               diff_blend.cpp diff_fragment.cpp diff_clear.cpp diff_lighting.cpp diff_lists.cpp diff_arrays.cpp
               diff_render_modes.cpp diff_eval.cpp diff_pixels.cpp
               diff_buffers.cpp diff_queries.cpp
               diff_multisample.cpp diff_imaging.cpp diff_raster_pos.cpp)
# The tests of miniGL's own API see miniGL's headers; the driver sees no GL header.
target_link_libraries(api_tests PRIVATE minigl_headers minigl_static Catch2::Catch2 Threads::Threads PNG::PNG ${CMAKE_DL_LIBS})
add_dependencies(api_tests minigl_gl_header)
catch_discover_tests(api_tests TEST_PREFIX "api: ")

# Textbook extension names (glActiveTextureARB, GL_TEXTURE0_ARB, GL_ARB_imaging's
# commands, <GL/glext.h>) compile as C and as C++ against the compat headers, link and
# reach the core commands.
foreach(lang c cxx)
  if(lang STREQUAL c)
    set(src glext_names.c)
  else()
    set(src glext_names_cxx.cpp)
  endif()
  add_executable(glext_names_${lang} ${src})
  target_link_libraries(glext_names_${lang} PRIVATE minigl_static)
  add_test(NAME api.glext_names_${lang} COMMAND glext_names_${lang})
endforeach()

# The display-list tests generated from gl.xml (tools/gen/gen_gl.py): every GL 1.0-1.5
# command in or out of a list as § 5.4 says (internal_api_test, miniGL alone: it
# counts the commands compiled), and the current-value commands against Mesa
# (the sequence "lists: current vertex attributes ...").
set(LIST_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${LIST_GEN}/list_cases.inc ${LIST_GEN}/diff_list_current.cpp
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen/gen_gl.py --xml ${MINIGL_GL_XML}
          --out-list-cases ${LIST_GEN}/list_cases.inc --out-list-current ${LIST_GEN}/diff_list_current.cpp
  DEPENDS ${PROJECT_SOURCE_DIR}/tools/gen/gen_gl.py ${MINIGL_GL_XML}
  COMMENT "Generating the display-list test tables from gl.xml"
  VERBATIM)
mgl_add_scenes(api_tests ${LIST_GEN}/diff_list_current.cpp)

# internal_api_test: miniGL alone, reading its internals (the compiled lists, the
# varying layout).
add_executable(internal_api_test $<TARGET_OBJECTS:mgl_catch_main> list_recording_test.cpp varying_layout_test.cpp
               snappable_bounds_test.cpp
               query_paths_test.cpp
               ${LIST_GEN}/list_cases.inc)
target_include_directories(internal_api_test PRIVATE ${PROJECT_SOURCE_DIR}/src ${LIST_GEN})
target_link_libraries(internal_api_test PRIVATE minigl_static minigl_headers glm::glm Catch2::Catch2)
catch_discover_tests(internal_api_test TEST_PREFIX "api: ")
