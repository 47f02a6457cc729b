# Meshes (include/minigl/mesh.h): OBJ loading, primitives, measurements. No GL here: the
# drawing is inline in the header, compiled against the includer's GL.
add_library(minigl_mesh SHARED obj.cpp mesh.cpp)
target_include_directories(minigl_mesh PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(minigl_mesh PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME mesh)
target_link_options(minigl_mesh PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/minigl_mesh.map)
set_property(TARGET minigl_mesh APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/minigl_mesh.map)
add_library(minigl::mesh ALIAS minigl_mesh)
install(FILES ${PROJECT_SOURCE_DIR}/include/minigl/mesh.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minigl)
install(TARGETS minigl_mesh EXPORT miniglTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
