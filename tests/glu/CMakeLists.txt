# GLU tests: miniGL's GLU (src/glu) against Debian's libGLU (libglu1-mesa-dev) in the
# same process.
#   glu_stream_test  both GLUs on a recording GL (gl_recorder.cpp): the calls each
#                    sends to GL, compared bit for bit; no rendering.
#   glu_render_test  scenes using GLU compiled twice (miniGL's GL/gl.h + GL/glu.h,
#                    Mesa's + Debian's) and rendered by miniGL and Mesa.
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)

# The recorder defines gl* and mgl* commands itself: this executable links neither GL
# library directly, only the two GLUs (miniGL's shared, so that its mgl* calls bind to
# the recorder's definitions as Debian's gl* calls do).
add_executable(glu_stream_test $<TARGET_OBJECTS:mgl_catch_main> gl_recorder.cpp glu_stream_test.cpp glu_mipmap_test.cpp glu_nurbs_test.cpp
               glu_nurbs_geometry_test.cpp)
target_link_libraries(glu_stream_test PRIVATE $<LINK_ONLY:minigl_glu_shared> PkgConfig::GLU Catch2::Catch2)
# minigl_glu_shared's interface would put miniGL's include directory (its GL/glu.h)
# before the system one; this test includes Debian's.
set_target_properties(glu_stream_test PROPERTIES ENABLE_EXPORTS ON)
catch_discover_tests(glu_stream_test TEST_PREFIX "glu: ")

add_executable(glu_render_test $<TARGET_OBJECTS:mgl_catch_main> glu_render_test.cpp)
mgl_add_scenes(glu_render_test glu_scenes.cpp)
# Each side's GLU: miniGL's static one under the miniGL compilation, libGLU under Mesa's.
target_link_libraries(glu_render_test PRIVATE mgl_harness $<LINK_ONLY:minigl_glu_static> PkgConfig::GLU Catch2::Catch2)
catch_discover_tests(glu_render_test TEST_PREFIX "glu: ")

# The tessellators: callbacks only, no GL at all.
add_executable(glu_tess_test $<TARGET_OBJECTS:mgl_catch_main> glu_tess_test.cpp)
target_link_libraries(glu_tess_test PRIVATE $<LINK_ONLY:minigl_glu_static> $<LINK_ONLY:minigl_static>
                      PkgConfig::GLU Catch2::Catch2)
catch_discover_tests(glu_tess_test TEST_PREFIX "glu: ")
