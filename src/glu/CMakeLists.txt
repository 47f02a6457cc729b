# libminigl_glu: miniGL's GLU 1.3, exporting mglu* names (GL/glu.h maps glu* onto
# them), built on the mgl* GL entry points. Static and shared, from the same objects.
add_library(minigl_glu_objects OBJECT
  registry.cpp
  error_strings.cpp
  project.cpp
  quadric.cpp
  tess/mesh.cpp
  tess/geom.cpp
  tess/priority_queue.cpp
  tess/normal.cpp
  tess/sweep.cpp
  tess/mono.cpp
  tess/render.cpp
  tess/tess.cpp
  mipmap/pixels.cpp
  mipmap/native2d.cpp
  mipmap/native3d.cpp
  mipmap/mipmap.cpp
  nurbs.cpp
  nurbs/bezier.cpp
  nurbs/render.cpp
  nurbs/mono_poly.cpp
  nurbs/trim.cpp
  nurbs/surface_tess.cpp)
target_link_libraries(minigl_glu_objects PUBLIC minigl_headers)
add_dependencies(minigl_glu_objects minigl_gl_header)

add_library(minigl_glu_static STATIC $<TARGET_OBJECTS:minigl_glu_objects>)
target_link_libraries(minigl_glu_static PUBLIC minigl_static)
add_library(minigl_glu_shared SHARED $<TARGET_OBJECTS:minigl_glu_objects>)
target_link_libraries(minigl_glu_shared PUBLIC minigl_shared PRIVATE m)
set_target_properties(minigl_glu_static PROPERTIES OUTPUT_NAME minigl_glu EXPORT_NAME glu_static)
set_target_properties(minigl_glu_shared PROPERTIES OUTPUT_NAME minigl_glu EXPORT_NAME glu
                      VERSION ${PROJECT_VERSION} SOVERSION 0)
target_link_options(minigl_glu_shared PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/minigl_glu.map)
set_property(TARGET minigl_glu_shared APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/minigl_glu.map)
add_library(minigl::glu ALIAS minigl_glu_shared)
add_library(minigl::glu_static ALIAS minigl_glu_static)

install(FILES ${PROJECT_SOURCE_DIR}/include/minigl/GL/glu.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minigl/GL)
install(TARGETS minigl_glu_static minigl_glu_shared EXPORT miniglTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# minigl-glu.pc, as Debian's glu.pc sits beside gl.pc: Requires minigl.
configure_file(${PROJECT_SOURCE_DIR}/cmake/minigl-glu.pc.in ${CMAKE_CURRENT_BINARY_DIR}/minigl-glu.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/minigl-glu.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
