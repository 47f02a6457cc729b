# libminigl, built in three steps:
#  1. GL/gl.h and the entry-point table are generated from gl.xml (tools/gen/gen_gl.py);
#  2. the hand-written sources compile into an object library;
#  3. the generator reads which mgl* entry points those objects define and writes a
#     stub for every other GL 1.5 command, so the whole API links and the gaps show.
# The static and the shared library are both made from the same objects.

set(GEN ${MINIGL_GENERATED_DIR})
set(GEN_SCRIPT ${PROJECT_SOURCE_DIR}/tools/gen/gen_gl.py)
set(GEN_EXTENSIONS --extension GL_EXT_compiled_vertex_array --extension GL_ARB_draw_instanced
    --extension GL_EXT_blend_equation_separate --extension GL_ARB_imaging)
# The test generators (tests/reliability) select the same commands.
set(MINIGL_GEN_EXTENSIONS ${GEN_EXTENSIONS} CACHE INTERNAL "gen_gl.py --extension arguments")

# The public headers whose mgl* declarations (besides GL's) the library exports.
set(MINIGL_EXPORT_HEADERS ${PROJECT_SOURCE_DIR}/include/minigl/minigl.h
    ${PROJECT_SOURCE_DIR}/include/minigl/textbook.h ${PROJECT_SOURCE_DIR}/include/minigl/GL/osmesa.h)
add_custom_command(
  OUTPUT ${GEN}/include/GL/gl.h ${GEN}/include/GL/glext.h ${GEN}/proc_table.cpp
         ${GEN}/minigl.map ${GEN}/dropin.ld ${GEN}/dropin.map ${GEN}/dropin_filter.c
  COMMAND ${Python3_EXECUTABLE} ${GEN_SCRIPT} --xml ${MINIGL_GL_XML} ${GEN_EXTENSIONS}
          --out-header ${GEN}/include/GL/gl.h --out-glext ${GEN}/include/GL/glext.h
          --out-procs ${GEN}/proc_table.cpp
          --exports-from ${MINIGL_EXPORT_HEADERS} --out-version-script ${GEN}/minigl.map
          --out-dropin-script ${GEN}/dropin.ld --out-dropin-version-script ${GEN}/dropin.map
          --out-dropin-filter ${GEN}/dropin_filter.c
  DEPENDS ${GEN_SCRIPT} ${MINIGL_GL_XML} ${MINIGL_EXPORT_HEADERS}
  COMMENT "Generating GL/gl.h from gl.xml"
  VERBATIM)
add_custom_target(minigl_gl_header DEPENDS ${GEN}/include/GL/gl.h ${GEN}/include/GL/glext.h)

# Include directories shared by the library and everything built against miniGL's
# headers inside this tree: <minigl/minigl.h>, <GL/osmesa.h>, the generated <GL/gl.h>.
add_library(minigl_headers INTERFACE)
target_include_directories(minigl_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/minigl>
  $<BUILD_INTERFACE:${GEN}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/minigl>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_dependencies(minigl_headers minigl_gl_header)

# In data-flow order: entry points and state, the vertex path, transform and
# clipping, setup, rasterization, per-fragment operations, surfaces.
# The span walks, one translation unit per instruction set and part of the state key
# (raster/span_walks.hpp), so that they compile in parallel.
set(MGL_SPAN_WALK_SOURCES
  raster/span_walks_sse2_filled.cpp raster/span_walks_sse2_thin.cpp raster/span_walks_sse2_shaded.cpp
  raster/span_walks_avx2_filled.cpp raster/span_walks_avx2_thin.cpp raster/span_walks_avx2_shaded.cpp)
add_library(minigl_objects OBJECT
  api/context.cpp
  api/osmesa.cpp
  api/state.cpp
  api/fragment_tests.cpp
  api/raster_pos.cpp
  api/accum.cpp
  api/matrix.cpp
  api/rasterization.cpp
  api/render_mode.cpp
  api/evaluators.cpp
  vertex/evaluator.cpp
  api/begin_end.cpp
  api/display_lists.cpp
  api/attrib.cpp
  lists/compiler.cpp
  api/texcoord_fog.cpp
  api/texture_objects.cpp
  api/texture_params.cpp
  api/texture_images.cpp
  pixel/pixel_format.cpp
  pixel/convert.cpp
  pixel/bitmap.cpp
  pixel/depth.cpp
  pixel/pack.cpp
  pixel/transfer.cpp
  pixel/unpack.cpp
  texture/compressed.cpp
  texture/formats.cpp
  texture/s3tc.cpp
  texture/sample.cpp
  fragment/shade.cpp
  api/vertex_arrays.cpp
  api/draw_arrays.cpp
  api/buffer_objects.cpp
  vertex/array_fetch.cpp
  api/framebuffer_ops.cpp
  api/pixel_rectangles.cpp
  api/pixel_transfer.cpp
  api/buffers.cpp
  api/multisample.cpp
  api/imaging.cpp
  api/queries.cpp
  api/blend.cpp
  api/lighting.cpp
  state/matrix_inverse.cpp
  state/state_query.cpp
  state/texture_state.cpp
  state/context.cpp
  state/errors.cpp
  state/varyings.cpp
  tnl/transform.cpp
  tnl/clip.cpp
  tnl/lighting.cpp
  tnl/viewport.cpp
  tnl/eye_space.cpp
  pipeline/validate.cpp
  pipeline/draw.cpp
  setup/setup.cpp
  setup/triangle.cpp
  setup/line.cpp
  setup/point.cpp
  setup/feedback.cpp
  setup/antialias.cpp
  backend/tiles.cpp
  backend/workers.cpp
  raster/triangle.cpp
  raster/bitmap.cpp
  raster/pixels.cpp
  raster/span.cpp
  surface/framebuffer.cpp
  surface/png.cpp
  textbook/lines.cpp
  textbook/clipping.cpp
  textbook/fill.cpp)
target_include_directories(minigl_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(minigl_objects PUBLIC minigl_headers glm::glm PNG::PNG)
# Lighting's per-vertex loops vectorize only when sqrt need not set errno and floor
# need not preserve floating-point traps; no value changes (nothing reads errno or
# the exception flags).
set_source_files_properties(tnl/lighting.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# The span walks instantiate their kernel for every state key and lane width: at -O3 one
# span.cpp took 154 s of a CI core, and instrumented by ASan+UBSan 9.5 minutes even at
# -O1; split in six units (260 s of CPU at -O3 in all, 60 s the longest), one of them
# (sse2_filled) instrumented at -O2 -g still took 259 s of a core. The sanitizer builds
# (ASan+UBSan, TSan, the fuzzers) therefore compile them uninstrumented: the Release
# suite's identity tests hold their bytes to the general walk's, which the sanitizers do
# check (span.cpp, the dispatch, is instrumented); under TSan a race on a tile's pixels
# shows only in the thread tests' byte comparison. Uninstrumented, a sanitizer build may
# as well link another tree's objects of them (MINIGL_SPAN_WALKS_FROM: the Release tree
# of the same sources, which tools/setup.sh builds first): CI then compiles them once.
set(MINIGL_SPAN_WALKS_FROM "" CACHE PATH "A build tree of these sources whose span-walk objects to link (sanitizer builds)")
# Linking another tree's objects, this tree's own are never built (not even by `all`:
# the ASan+UBSan build of everything spent 80 s of CI compiling objects it did not link).
if(MINIGL_SPAN_WALKS_FROM)
  set(MGL_SPAN_WALKS_EXCLUDE EXCLUDE_FROM_ALL)
endif()
add_library(minigl_span_walks OBJECT ${MGL_SPAN_WALKS_EXCLUDE} ${MGL_SPAN_WALK_SOURCES})
target_include_directories(minigl_span_walks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(minigl_span_walks PUBLIC minigl_headers glm::glm)
add_dependencies(minigl_span_walks minigl_gl_header)
if(MINIGL_SANITIZE OR MINIGL_TSAN)
  target_compile_options(minigl_span_walks PRIVATE -fno-sanitize=all)
endif()
if(MINIGL_SPAN_WALKS_FROM)
  set(MGL_SPAN_WALK_OBJECTS)
  foreach(src ${MGL_SPAN_WALK_SOURCES})
    list(APPEND MGL_SPAN_WALK_OBJECTS ${MINIGL_SPAN_WALKS_FROM}/src/CMakeFiles/minigl_span_walks.dir/${src}.o)
  endforeach()
  set_source_files_properties(${MGL_SPAN_WALK_OBJECTS} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
else()
  set(MGL_SPAN_WALK_OBJECTS $<TARGET_OBJECTS:minigl_span_walks>)
endif()
add_dependencies(minigl_objects minigl_gl_header)

add_custom_command(
  OUTPUT ${GEN}/stubs.cpp
  COMMAND ${Python3_EXECUTABLE} ${GEN_SCRIPT} --xml ${MINIGL_GL_XML} ${GEN_EXTENSIONS}
          --out-stubs ${GEN}/stubs.cpp --scan-objects $<TARGET_OBJECTS:minigl_objects>
  DEPENDS ${GEN_SCRIPT} ${MINIGL_GL_XML} minigl_objects $<TARGET_OBJECTS:minigl_objects>
  COMMAND_EXPAND_LISTS
  COMMENT "Generating stubs for GL commands not implemented yet"
  VERBATIM)

foreach(kind static shared)
  string(TOUPPER ${kind} KIND)
  add_library(minigl_${kind} ${KIND} $<TARGET_OBJECTS:minigl_objects> ${MGL_SPAN_WALK_OBJECTS}
              ${GEN}/proc_table.cpp ${GEN}/stubs.cpp)
  target_include_directories(minigl_${kind} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # GLM is header-only and used inside the library only: it is not part of the
  # installed link interface.
  target_link_libraries(minigl_${kind} PUBLIC minigl_headers PRIVATE $<BUILD_INTERFACE:glm::glm> PNG::PNG)
  set_target_properties(minigl_${kind} PROPERTIES OUTPUT_NAME minigl EXPORT_NAME gl_${kind})
endforeach()
set_target_properties(minigl_shared PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0 EXPORT_NAME gl)
# Only the API is in the dynamic symbol table: the generated version script names
# every mgl* export (GL commands, their ARB/EXT aliases, OSMesa, the context and
# textbook APIs) and makes everything else local -- internal C++ symbols, and the
# std:: typeinfo and template instances that the hidden visibility preset cannot
# hide because libstdc++'s headers declare them with default visibility.
target_link_options(minigl_shared PRIVATE -Wl,--version-script=${GEN}/minigl.map)
set_property(TARGET minigl_shared APPEND PROPERTY LINK_DEPENDS ${GEN}/minigl.map)
find_package(Threads REQUIRED)
target_link_libraries(minigl_shared PRIVATE Threads::Threads)

# The drop-in libraries, for binaries built against Mesa: the same objects, with the
# standard names (glClear, glActiveTextureARB, OSMesaMakeCurrent) defined as the mgl*
# functions themselves by a generated linker script, and only those exported.
# libOSMesa.so.8 holds the implementation; libGL.so.1 is a filter on it (DT_FILTER,
# generated empty functions that only give it the symbol table):
# the dynamic linker takes every symbol from libOSMesa.so.8, so a process that loads
# both (a GLU or GLUT program) has one miniGL, not two with separate state.
add_library(minigl_dropin SHARED $<TARGET_OBJECTS:minigl_objects> ${MGL_SPAN_WALK_OBJECTS} ${GEN}/proc_table.cpp
            ${GEN}/stubs.cpp)
target_include_directories(minigl_dropin PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(minigl_dropin PRIVATE minigl_headers glm::glm PNG::PNG Threads::Threads)
target_link_options(minigl_dropin PRIVATE -Wl,--version-script=${GEN}/dropin.map ${GEN}/dropin.ld)
set_property(TARGET minigl_dropin APPEND PROPERTY LINK_DEPENDS ${GEN}/dropin.map ${GEN}/dropin.ld)
set_target_properties(minigl_dropin PROPERTIES OUTPUT_NAME OSMesa VERSION 8.0.0 SOVERSION 8
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/dropin)
add_library(minigl_dropin_gl SHARED ${GEN}/dropin_filter.c)
target_link_options(minigl_dropin_gl PRIVATE -Wl,--version-script=${GEN}/dropin.map -Wl,--filter=libOSMesa.so.8)
set_property(TARGET minigl_dropin_gl APPEND PROPERTY LINK_DEPENDS ${GEN}/dropin.map)
set_target_properties(minigl_dropin_gl PROPERTIES OUTPUT_NAME GL VERSION 1.7.0 SOVERSION 1
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/dropin)
add_dependencies(minigl_dropin_gl minigl_dropin)
target_link_libraries(minigl_static PUBLIC Threads::Threads)
# libpng is needed by users of the static library.
# C programs link the static library with the C driver, which needs the C++ runtime.
target_link_libraries(minigl_static INTERFACE PNG::PNG stdc++ m)

add_library(minigl::gl ALIAS minigl_shared)
add_library(minigl::gl_static ALIAS minigl_static)

# --- Installation: headers, libraries, pkg-config file, CMake package ---
# Further components (GLU, GLUT) join through minigl_install_component (cmake/MiniglPackage.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/MiniglPackage.cmake)
install(FILES ${PROJECT_SOURCE_DIR}/include/minigl/minigl.h ${PROJECT_SOURCE_DIR}/include/minigl/textbook.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minigl)
install(FILES ${PROJECT_SOURCE_DIR}/include/minigl/GL/osmesa.h ${GEN}/include/GL/gl.h ${GEN}/include/GL/glext.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minigl/GL)
install(TARGETS minigl_static minigl_shared minigl_headers EXPORT miniglTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT miniglTargets NAMESPACE minigl:: DESTINATION ${MINIGL_CMAKE_INSTALL_DIR})
# The drop-in libraries go to a directory of their own (lib/minigl), so that they
# replace Mesa's only for programs run with LD_LIBRARY_PATH (or linked) pointing there.
install(TARGETS minigl_dropin minigl_dropin_gl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/minigl)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/miniglConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/miniglConfig.cmake INSTALL_DESTINATION ${MINIGL_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/miniglConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/miniglConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/miniglConfigVersion.cmake
        DESTINATION ${MINIGL_CMAKE_INSTALL_DIR})
configure_file(${PROJECT_SOURCE_DIR}/cmake/minigl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/minigl.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/minigl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# GLU 1.3 on top of the library (src/glu).
add_subdirectory(glu)
