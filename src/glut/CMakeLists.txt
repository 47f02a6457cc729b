# miniGL's GLUT (include/minigl/GL/glut.h), built twice from the same sources:
#   miniglut       on miniGL's context API: the library GLUT programs link (miniglut.pc,
#                  minigl::glut);
#   miniglut_static the same objects on miniGL's static library, headless (the fuzzers);
#   miniglut_mesa  compiled against Mesa's headers, on OSMesa: the same GLUT layer over
#                  the reference, so any GLUT program renders through both and compares
#                  (build tree only; needs OSMesa, as the tests do).
# The bitmap fonts, made at build time from the X fonts of xfonts-base and xfonts-75dpi.
set(X_FONTS /usr/share/fonts/X11 CACHE PATH "X11 font directory (xfonts-base, xfonts-75dpi)")
set(x ${X_FONTS}/75dpi)
set(q 39:${x}/FONT.pcf.gz:0x2019,45:${x}/FONT.pcf.gz:0x2212,96:${x}/FONT.pcf.gz:0x2018)
set(font_specs fixed8x13=${X_FONTS}/misc/8x13-ISO8859-1.pcf.gz fixed9x15=${X_FONTS}/misc/9x15-ISO8859-1.pcf.gz)
set(font_files ${X_FONTS}/misc/8x13-ISO8859-1.pcf.gz ${X_FONTS}/misc/9x15-ISO8859-1.pcf.gz)
foreach(pair times_roman10:timR10 times_roman24:timR24 helvetica10:helvR10 helvetica12:helvR12 helvetica18:helvR18)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 name)
  list(GET pair 1 file)
  string(REPLACE FONT ${file} overrides "${q}")
  list(APPEND font_specs "${name}=${x}/${file}-ISO8859-1.pcf.gz,${overrides}")
  list(APPEND font_files ${x}/${file}-ISO8859-1.pcf.gz ${x}/${file}.pcf.gz)
endforeach()
foreach(f ${font_files})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "GLUT's bitmap fonts are made from ${f}: install xfonts-base and xfonts-75dpi (tools/setup.sh deps)")
  endif()
endforeach()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bitmap_fonts.inc
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_bitmap_fonts.py ${CMAKE_CURRENT_BINARY_DIR}/bitmap_fonts.inc ${font_specs}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_bitmap_fonts.py ${font_files}
  COMMENT "Making GLUT's bitmap fonts from the X fonts" VERBATIM)
set(MINIGLUT_SOURCES window.cpp main_loop.cpp geometry.cpp teapot.cpp fonts.cpp ${CMAKE_CURRENT_BINARY_DIR}/bitmap_fonts.inc)

# The windowed backend needs GLFW (libglfw3-dev) on X11; without it every run is headless.
find_package(glfw3 3.3 QUIET)
find_package(X11 QUIET)
set(MINIGLUT_WINDOWED_BACKEND ${glfw3_FOUND} CACHE INTERNAL "miniglut has the GLFW backend")
if(glfw3_FOUND AND X11_FOUND)
  set(MINIGLUT_WINDOWED window_glfw.cpp window_glfw_x11.cpp)
else()
  set(MINIGLUT_WINDOWED_BACKEND OFF CACHE INTERNAL "miniglut has the GLFW backend")
  set(MINIGLUT_WINDOWED window_none.cpp)
  message(STATUS "miniglut: GLFW or X11 not found: headless only")
endif()
# The layer's objects, compiled once for the library and for miniglut_static.
add_library(miniglut_objects OBJECT ${MINIGLUT_SOURCES} context_minigl.cpp)
set_target_properties(miniglut_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(miniglut_objects PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(miniglut_objects PRIVATE minigl_headers PNG::PNG)
add_library(miniglut SHARED $<TARGET_OBJECTS:miniglut_objects> ${MINIGLUT_WINDOWED})
target_link_libraries(miniglut PUBLIC minigl_shared PRIVATE PNG::PNG)
if(glfw3_FOUND AND X11_FOUND)
  target_link_libraries(miniglut PRIVATE glfw X11::X11)
endif()
if(TARGET minigl::glu)
  target_link_libraries(miniglut PUBLIC minigl::glu)
endif()
set_target_properties(miniglut PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME glut)
target_link_options(miniglut PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/miniglut.map)
set_property(TARGET miniglut APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/miniglut.map)
add_library(minigl::glut ALIAS miniglut)
# Headless only, on miniGL's static library: for the fuzzers (tests/fuzz), whose command
# stream and GLUT windows must share one miniGL (build tree only).
add_library(miniglut_static STATIC $<TARGET_OBJECTS:miniglut_objects> window_none.cpp)
target_link_libraries(miniglut_static PUBLIC minigl_static PRIVATE PNG::PNG)

if(TARGET PkgConfig::OSMESA)
  # GLUT's headers copied where no miniGL header is: GL/gl.h, GL/glu.h and GL/osmesa.h
  # then come from Mesa (the system's include directory).
  set(mesa_include ${CMAKE_CURRENT_BINARY_DIR}/mesa_include)
  foreach(h glut.h freeglut.h freeglut_std.h freeglut_ext.h)
    configure_file(${PROJECT_SOURCE_DIR}/include/minigl/GL/${h} ${mesa_include}/GL/${h} COPYONLY)
  endforeach()
  add_library(miniglut_mesa STATIC ${MINIGLUT_SOURCES} context_osmesa.cpp window_none.cpp)
  target_include_directories(miniglut_mesa BEFORE PUBLIC ${mesa_include})
  target_compile_definitions(miniglut_mesa PRIVATE MINIGLUT_ON_MESA=1)
  target_include_directories(miniglut_mesa PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(miniglut_mesa PUBLIC PkgConfig::OSMESA PRIVATE PNG::PNG)
  # GLUT programs call GLU; on Mesa that is Debian's libGLU (after OSMesa, so that its
  # GL calls resolve to OSMesa's), and C programs need the C++ runtime of this library.
  target_link_libraries(miniglut_mesa INTERFACE GLU stdc++ m)
endif()

install(FILES ${PROJECT_SOURCE_DIR}/include/minigl/GL/glut.h ${PROJECT_SOURCE_DIR}/include/minigl/GL/freeglut.h
              ${PROJECT_SOURCE_DIR}/include/minigl/GL/freeglut_std.h ${PROJECT_SOURCE_DIR}/include/minigl/GL/freeglut_ext.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minigl/GL)
install(TARGETS miniglut EXPORT miniglTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH MINIGL_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" MINIGL_PC_TO_PREFIX "${MINIGL_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/miniglut.pc.in ${CMAKE_CURRENT_BINARY_DIR}/miniglut.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/miniglut.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
