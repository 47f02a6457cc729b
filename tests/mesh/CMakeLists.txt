# The mesh module (include/minigl/mesh.h, src/mesh): OBJ reading and its errors, the
# primitives and measurements; the mesh tool's view against Mesa. The tool's own tests
# are in tools/mesh.
add_executable(mesh_test mesh_test.cpp $<TARGET_OBJECTS:mgl_catch_main>)
target_link_libraries(mesh_test PRIVATE minigl_mesh Catch2::Catch2)
catch_discover_tests(mesh_test TEST_PREFIX "mesh: ")

# mgl-mesh's view (tools/mesh/mesh_view.h) drawn by miniGL and by Mesa, compared: every
# primitive, each drawing path, wireframe over fill, and an OBJ file with materials.
set(MESH_TOOL_DIR ${PROJECT_SOURCE_DIR}/tools/mesh)
add_executable(mesh_render_test ${MESH_TOOL_DIR}/tests/mesh_render_test.cpp $<TARGET_OBJECTS:mgl_catch_main>)
mgl_add_scenes(mesh_render_test ${MESH_TOOL_DIR}/tests/mesh_scenes.cpp)
target_link_libraries(mesh_render_test PRIVATE mgl_harness minigl_mesh PNG::PNG Catch2::Catch2)
set_source_files_properties(${MESH_TOOL_DIR}/tests/mesh_scenes.cpp PROPERTIES
                            COMPILE_DEFINITIONS MGL_MESH_TEST_DIR="${MESH_TOOL_DIR}/tests")
catch_discover_tests(mesh_render_test TEST_PREFIX "mesh: " PROPERTIES LABELS agreement)
