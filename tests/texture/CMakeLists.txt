# Texture tests: the differential sequences of texture state, objects, images and
# errors (diff_texture_*.cpp, compiled twice like tests/api's and compared with Mesa
# entry by entry by tests/api's driver), and the storage-level tests of texture images.
find_package(Threads REQUIRED)

add_executable(texture_tests
  $<TARGET_OBJECTS:mgl_catch_main>
  $<TARGET_OBJECTS:mgl_api_log>
  $<TARGET_OBJECTS:mgl_differential_driver>
  storage_test.cpp)
mgl_add_scenes(texture_tests texture_table.cpp diff_texture_state.cpp diff_texture_images.cpp diff_texture_errors.cpp diff_texture_lists.cpp
  diff_texture_compressed.cpp)
# storage_test.cpp sees miniGL's headers and its internals (it links statically).
target_include_directories(texture_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(texture_tests PRIVATE minigl_headers minigl_static Catch2::Catch2 Threads::Threads)
catch_discover_tests(texture_tests TEST_PREFIX "texture: ")
