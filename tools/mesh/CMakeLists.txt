# mgl-mesh: a mesh file or primitive rendered headlessly through miniGL to a PNG
# (mgl_mesh.cpp; the view it draws is mesh_view.h, shared with its render test and
# the benchmark's mesh workload).
add_executable(mgl-mesh mgl_mesh.cpp)
target_link_libraries(mgl-mesh PRIVATE minigl_shared minigl_headers minigl_mesh PNG::PNG)
# Installed, it finds libminigl and libminigl_mesh beside it, wherever the prefix is.
set_target_properties(mgl-mesh PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS mgl-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The tool itself: an OBJ file to a PNG, a turntable sheet, the message for a malformed file.
set(T ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set(O ${CMAKE_CURRENT_BINARY_DIR}/test-output)
add_test(NAME mesh.tool_renders_obj
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mgl-mesh> -DRC=0
                 "-DARGS=--info;--wireframe;--size;160x120;${T}/models/two_boxes.obj;${O}/two_boxes.png"
                 "-DEXPECT=16 vertices, 24 triangles, 2 groups, 2 materials, 0 textures.*area 12, volume 2,.*wrote .*two_boxes.png \\(160x120, 1 view, 24 triangles"
                 -DPNG=${O}/two_boxes.png -DPNG_SIZE=160x120 -P ${T}/expect_tool.cmake)
add_test(NAME mesh.tool_turntable
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mgl-mesh> -DRC=0
                 "-DARGS=--primitive;torus;--turntable;6;--size;64x48;--draw;list;${O}/turntable.png"
                 "-DEXPECT=wrote .*turntable.png \\(192x96, 6 views, 4096 triangles"
                 -DPNG=${O}/turntable.png -DPNG_SIZE=192x96 -P ${T}/expect_tool.cmake)
add_test(NAME mesh.tool_malformed_obj
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mgl-mesh> -DRC=1
                 "-DARGS=${T}/models/malformed.obj;${O}/malformed.png"
                 "-DEXPECT=^mgl-mesh: [^\n]*/malformed.obj:7: face: vertex index 5 but only 4 vertices are defined so far"
                 -P ${T}/expect_tool.cmake)
add_test(NAME mesh.tool_extremes
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mgl-mesh> -DRC=0
                 "-DARGS=--size;48x32;--wireframe;${T}/models/extremes.obj;${O}/extremes.png"
                 "-DEXPECT=wrote .*extremes.png \\(48x32, 1 view, 2 triangles" -DPNG=${O}/extremes.png -DPNG_SIZE=48x32
                 -P ${T}/expect_tool.cmake)
add_test(NAME mesh.tool_nan_inf
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mgl-mesh> -DRC=0
                 "-DARGS=--size;48x32;${T}/models/nan_inf.obj;${O}/nan_inf.png"
                 "-DEXPECT=wrote .*nan_inf.png \\(48x32, 1 view, 2 triangles" -DPNG=${O}/nan_inf.png -DPNG_SIZE=48x32
                 -P ${T}/expect_tool.cmake)
add_test(NAME mesh.tool_textured_obj
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mgl-mesh> -DRC=0
                 "-DARGS=--info;--size;96x72;${T}/models/textured_box.obj;${O}/textured_box.png"
                 "-DEXPECT=2 groups, 2 materials, 1 textures\n.*wrote .*textured_box.png \\(96x72, 1 view, 12 triangles"
                 -DPNG=${O}/textured_box.png -DPNG_SIZE=96x72 -P ${T}/expect_tool.cmake)
set_tests_properties(mesh.tool_textured_obj PROPERTIES LABELS mesh)
set_tests_properties(mesh.tool_renders_obj mesh.tool_turntable mesh.tool_malformed_obj mesh.tool_extremes
                     mesh.tool_nan_inf PROPERTIES LABELS mesh)
