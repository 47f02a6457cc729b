# Render agreement tests: every scene drawn by miniGL and by Mesa in the same run and
# compared pixel by pixel (never against stored images). Each Catch2 test case is its
# own CTest test; failures leave images in ${CMAKE_BINARY_DIR}/test-output.
add_executable(render_tests
  $<TARGET_OBJECTS:mgl_catch_main>
  render_check.cpp
  coverage_test.cpp
  smooth_depth_test.cpp
  feature_test.cpp
  line_point_test.cpp
  random_lines_test.cpp
  blend_test.cpp
  fragment_test.cpp
  lighting_test.cpp smooth_test.cpp
  array_test.cpp
  list_test.cpp
  texture_test.cpp eval_test.cpp pixel_test.cpp)
target_link_libraries(render_tests PRIVATE mgl_harness mgl_core_scenes Catch2::Catch2)
# matrix_steps.hpp names the steps of a scene; it is side-neutral.
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/scenes)
catch_discover_tests(render_tests TEST_PREFIX "render: " PROPERTIES LABELS agreement)

# Random differential scenes (#19): seeded batches of random state, miniGL against Mesa.
add_executable(random_state_test $<TARGET_OBJECTS:mgl_catch_main> random_state_test.cpp)
target_link_libraries(random_state_test PRIVATE mgl_harness mgl_core_scenes Catch2::Catch2)
target_include_directories(random_state_test PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/scenes)
catch_discover_tests(random_state_test TEST_PREFIX "render: ")
# CI's seeds: 1-150, from the first seed on, every seed agreeing (the first that does not
# is 2124; docs/random-state.md lists the open seeds), in two shards of one case each.
# Widen the range as the open seeds are settled, never skip a seed.
foreach(shard IN ITEMS "1;75" "76;75")
  list(GET shard 0 first)
  list(GET shard 1 count)
  math(EXPR last "${first} + ${count} - 1")
  add_test(NAME "render: random state seeds ${first}-${last} agree with Mesa"
           COMMAND random_state_test "random state: seeds of case 1 agree with Mesa")
  set_tests_properties("render: random state seeds ${first}-${last} agree with Mesa" PROPERTIES
                       ENVIRONMENT "MGL_RANDOM_FIRST_SEED=${first};MGL_RANDOM_SEEDS=${count}" LABELS agreement)
endforeach()
# The feature groups that joined the generator later (random_state.hpp): 16 seeds each
# from the first, in which every seed agrees (docs/random-state.md).
foreach(group IN ITEMS "texture;1;16" "fog;1;16" "fragment;1;16" "raster;1;16" "all;1;16")
  list(GET group 0 name)
  list(GET group 1 first)
  list(GET group 2 count)
  math(EXPR last "${first} + ${count} - 1")
  add_test(NAME "render: random state ${name} seeds ${first}-${last} agree with Mesa"
           COMMAND random_state_test "random state ${name}: seeds agree with Mesa")
  set_tests_properties("render: random state ${name} seeds ${first}-${last} agree with Mesa" PROPERTIES
                       ENVIRONMENT "MGL_RANDOM_FIRST_SEED=${first};MGL_RANDOM_SEEDS=${count}" LABELS agreement)
endforeach()

# A command-line companion for investigating failures by hand (not a test). The sanitizer
# builds make it only when asked (`--target render_compare`): no test runs it.
add_executable(render_compare render_compare.cpp)
target_link_libraries(render_compare PRIVATE mgl_harness mgl_core_scenes)
if(MINIGL_SANITIZE)
  set_target_properties(render_compare PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

# The identity tests (label identity): miniGL against itself, every scene of the core and
# textbook registries, one test per scene. The ASan+UBSan build of tools/setup.sh leaves
# them out (MINIGL_BUILD_IDENTITY_TESTS=OFF): the agreement tests take the same walks and
# thread counts in other combinations, and instrumented they would take a third of CI.
if(MINIGL_BUILD_IDENTITY_TESTS)
  # Thread-count determinism of the binned back end: miniGL against itself, every scene of
  # the core and textbook registries with 1, 2 and 8 worker threads, one test per scene.
  add_executable(thread_determinism_test $<TARGET_OBJECTS:mgl_catch_main> thread_determinism_test.cpp)
  target_link_libraries(thread_determinism_test PRIVATE mgl_harness mgl_core_scenes mgl_textbook_scenes minigl_headers
    Catch2::Catch2)
  target_include_directories(thread_determinism_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  catch_discover_tests(thread_determinism_test TEST_PREFIX "render: " PROPERTIES LABELS identity)

  # The specialized pixel walks against the general walk (src/raster/span.hpp): miniGL
  # against itself, every scene of the core and textbook registries, one test per scene.
  add_executable(raster_path_test $<TARGET_OBJECTS:mgl_catch_main> raster_path_test.cpp)
  target_link_libraries(raster_path_test PRIVATE mgl_harness mgl_core_scenes mgl_textbook_scenes minigl_headers
    Catch2::Catch2)
  # Forcing a walk is internal to the library (raster/span.hpp), which links statically.
  target_include_directories(raster_path_test PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  catch_discover_tests(raster_path_test TEST_PREFIX "render: " PROPERTIES LABELS identity)
endif()

# The back end's tile commands and state slots, driven directly (internal API).
add_executable(backend_test $<TARGET_OBJECTS:mgl_catch_main> tile_commands_test.cpp)
target_link_libraries(backend_test PRIVATE minigl_static glm::glm Catch2::Catch2)
target_include_directories(backend_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
catch_discover_tests(backend_test TEST_PREFIX "render: ")
