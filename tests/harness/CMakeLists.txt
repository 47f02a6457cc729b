# The comparison harness: a static library (mgl_harness) that renders a scene through
# miniGL and through Mesa in one process and compares the results, plus the CMake
# function mgl_add_scenes() (MglScenes.cmake) for compiling scene files twice.
#
# render_side.cpp is the one renderer, compiled once per side; the rest is side-neutral
# and sees no GL header at all.
include(${CMAKE_CURRENT_SOURCE_DIR}/MglScenes.cmake)

add_library(mgl_harness_render_minigl OBJECT render_side.cpp)
target_compile_definitions(mgl_harness_render_minigl PRIVATE MGL_SCENE_SIDE=minigl)
target_link_libraries(mgl_harness_render_minigl PRIVATE minigl_headers)
add_dependencies(mgl_harness_render_minigl minigl_gl_header)

add_library(mgl_harness_render_mesa OBJECT render_side.cpp)
target_compile_definitions(mgl_harness_render_mesa PRIVATE MGL_SCENE_SIDE=mesa)
target_link_libraries(mgl_harness_render_mesa PRIVATE PkgConfig::OSMESA)
if(MINIGL_SANITIZE)
  target_compile_options(mgl_harness_render_mesa PRIVATE -fno-sanitize=all)  # as in mgl_add_scenes
endif()

add_library(mgl_harness STATIC
  harness.cpp
  scene_registry.cpp
  $<TARGET_OBJECTS:mgl_harness_render_minigl>
  $<TARGET_OBJECTS:mgl_harness_render_mesa>)
target_include_directories(mgl_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mgl_harness PRIVATE MGL_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
# Link-only, so that neither side's GL headers reach the harness's users.
target_link_libraries(mgl_harness PRIVATE $<LINK_ONLY:minigl_static> $<LINK_ONLY:PkgConfig::OSMESA> PNG::PNG)
add_dependencies(mgl_harness mgl_harness_render_minigl mgl_harness_render_mesa)

# Self-tests of the harness: comparison arithmetic on synthetic images, both registries
# agreeing, and the Mesa side really being llvmpipe.
add_executable(harness_selftest harness_selftest.cpp $<TARGET_OBJECTS:mgl_catch_main>)
mgl_add_scenes(harness_selftest selftest_scenes.cpp)
target_link_libraries(harness_selftest PRIVATE mgl_harness Catch2::Catch2)
catch_discover_tests(harness_selftest TEST_PREFIX "harness: ")
