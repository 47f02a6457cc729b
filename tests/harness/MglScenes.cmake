# mgl_add_scenes(<target> <sources...>)
#
# Compiles scene sources twice: once against miniGL's headers with MGL_SCENE_SIDE=minigl
# and once against Mesa's system headers with MGL_SCENE_SIDE=mesa, each as an OBJECT
# library, and links both sets of objects into <target>, so that every scene's static
# registrar reaches the final link (a static archive would let the linker drop them).
#
# <target> may be an executable, a shared or module library, or an INTERFACE library;
# in the last case the objects go onto the link line of whatever links <target>. The
# miniGL library (static) and Mesa's libOSMesa are linked with them, link-only, so
# that no include directory of either side leaks into <target>'s own sources.
#
# Scene sources see tests/harness (scene.hpp) and their own directory on the include path.
set(MGL_HARNESS_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "tests/harness")

function(mgl_add_scenes target)
  if(NOT ARGN)
    message(FATAL_ERROR "mgl_add_scenes(${target}): no sources")
  endif()
  # One pair of object libraries per call, so a target may call this more than once.
  get_property(count GLOBAL PROPERTY MGL_SCENE_SET_COUNT)
  if(NOT count)
    set(count 0)
  endif()
  math(EXPR count "${count} + 1")
  set_property(GLOBAL PROPERTY MGL_SCENE_SET_COUNT ${count})

  set(source_paths)
  foreach(src IN LISTS ARGN)
    if(IS_ABSOLUTE ${src})
      list(APPEND source_paths ${src})
    else()
      list(APPEND source_paths ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    endif()
  endforeach()

  get_target_property(type ${target} TYPE)
  foreach(side minigl mesa)
    set(lib ${target}_scenes${count}_${side})
    add_library(${lib} OBJECT ${source_paths})
    target_compile_definitions(${lib} PRIVATE MGL_SCENE_SIDE=${side})
    target_include_directories(${lib} PRIVATE ${MGL_HARNESS_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    if(side STREQUAL "minigl")
      target_link_libraries(${lib} PRIVATE minigl_headers)
      add_dependencies(${lib} minigl_gl_header)
      set(runtime minigl_static)
    else()
      # Mesa's headers are the system ones; the imported target adds any flags osmesa.pc has.
      target_link_libraries(${lib} PRIVATE PkgConfig::OSMESA)
      set(runtime PkgConfig::OSMESA)
      # The sanitizer builds leave the Mesa side uninstrumented: it is the miniGL side's
      # source, which they do instrument, calling into Mesa, which they do not (a third
      # of the ASan+UBSan build's time otherwise).
      if(MINIGL_SANITIZE)
        target_compile_options(${lib} PRIVATE -fno-sanitize=all)
      endif()
    endif()
    if(type STREQUAL "INTERFACE_LIBRARY")
      target_link_libraries(${target} INTERFACE $<TARGET_OBJECTS:${lib}> $<LINK_ONLY:${runtime}>)
      add_dependencies(${target} ${lib})
    else()
      target_sources(${target} PRIVATE $<TARGET_OBJECTS:${lib}>)
      target_link_libraries(${target} PRIVATE $<LINK_ONLY:${runtime}>)
      add_dependencies(${target} ${lib})
    endif()
  endforeach()
endfunction()
