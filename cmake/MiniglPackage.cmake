# How a part of miniGL joins the installed package (included by src/CMakeLists.txt
# before any part installs itself).
#
# The CMake package `minigl` is made of components: `gl` (minigl::gl, minigl::gl_static,
# always there) and one per further library. A component installs its targets with
#
#   minigl_install_component(glu TARGETS minigl_glu_shared minigl_glu_static
#                            PKGCONFIG ${PROJECT_SOURCE_DIR}/cmake/miniglu.pc.in)
#
# which installs the targets (give each an EXPORT_NAME: glu, glu_static, so users see
# minigl::glu), writes lib/cmake/minigl/minigl-glu-targets.cmake, and installs the
# configured .pc file into lib/pkgconfig. Nothing else changes: miniglConfig.cmake
# loads every minigl-*-targets.cmake it finds, and find_package(minigl COMPONENTS glu)
# fails when that file is missing. In the .pc template use
#   prefix=${pcfiledir}/@MINIGL_PC_TO_PREFIX@
# (relocatable, like minigl.pc) and `Requires: minigl` for what it builds on.
include_guard(GLOBAL)
include(GNUInstallDirs)

set(MINIGL_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/minigl)
# The .pc files find their prefix relative to themselves, so `cmake --install --prefix
# DIR` gives a working package wherever DIR is.
file(RELATIVE_PATH MINIGL_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" MINIGL_PC_TO_PREFIX "${MINIGL_PC_TO_PREFIX}")

function(minigl_install_component component)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PKGCONFIG" "TARGETS")
  if(NOT arg_TARGETS)
    message(FATAL_ERROR "minigl_install_component(${component}): no TARGETS")
  endif()
  install(TARGETS ${arg_TARGETS} EXPORT minigl_${component}_targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT minigl_${component}_targets NAMESPACE minigl:: FILE minigl-${component}-targets.cmake
          DESTINATION ${MINIGL_CMAKE_INSTALL_DIR})
  if(arg_PKGCONFIG)
    get_filename_component(pc_name ${arg_PKGCONFIG} NAME)
    string(REGEX REPLACE "\\.in$" "" pc_name ${pc_name})
    configure_file(${arg_PKGCONFIG} ${PROJECT_BINARY_DIR}/pkgconfig/${pc_name} @ONLY)
    install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${pc_name} DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endif()
endfunction()
