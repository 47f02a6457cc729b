cmake_minimum_required(VERSION 3.25)
project(minigl VERSION 0.1.0 LANGUAGES C CXX)

# miniGL: a software implementation of the OpenGL 1.5 fixed-function pipeline.
# The library itself depends only on GLM (header-only) and libpng; Mesa's OSMesa is
# used by the tests, the comparison tools and the benchmarks as the reference.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MINIGL_BUILD_TESTS "Build the test suite (needs Catch2 and OSMesa)" ON)
option(MINIGL_BUILD_BENCH "Build the benchmarks (needs OSMesa)" ON)
option(MINIGL_BUILD_DEMOS "Build the demos" ON)
option(MINIGL_BUILD_IDENTITY_TESTS "Build the identity tests: every scene through every pixel walk and thread count" ON)
option(MINIGL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MINIGL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; with MINIGL_SANITIZE)" OFF)
option(MINIGL_TSAN "Build with ThreadSanitizer (the thread tests of tests/reliability)" OFF)

add_compile_options(-Wall -Wextra)
# Agreement with Mesa depends on where multiply-adds are fused: explicitly (std::fma)
# where Mesa's generated code fuses them, never behind our back elsewhere.
add_compile_options(-ffp-contract=off)
if(MINIGL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MINIGL_TSAN)
  add_compile_options(-fsanitize=thread)
  add_link_options(-fsanitize=thread)
endif()
if(MINIGL_FUZZ)
  # Coverage for libFuzzer in the library and the decoder; the fuzz targets add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# The programs (tests, tools, demos, bench) link with GNU gold where GCC has it (binutils
# does): render_tests took 0.18 s of CPU instead of ld.bfd's 0.81 s. The libraries keep
# the default linker: their version scripts, the drop-in's linker script and its
# DT_FILTER are what tests/install checks. Not with clang (the fuzzer build): gold warns
# about every local symbol of clang 14's ASan runtime.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold MINIGL_HAVE_GOLD)
endif()
if(MINIGL_HAVE_GOLD)
  string(APPEND CMAKE_EXE_LINKER_FLAGS " -fuse-ld=gold")
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(glm REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(MINIGL_GL_XML /usr/share/khronos-api/gl.xml CACHE FILEPATH "Khronos registry gl.xml (package khronos-api)")
set(MINIGL_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)

add_subdirectory(src)

if(MINIGL_BUILD_TESTS OR MINIGL_BUILD_BENCH)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
# GLUT after OSMesa is known: its Mesa build (miniglut_mesa) comes with the tests.
add_subdirectory(src/glut)
add_subdirectory(src/mesh)
if(MINIGL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The side-by-side gallery report: the main job of the README. It renders the scenes
  # of tests/scenes through the comparison harness, so it is built with the tests.
  add_subdirectory(tools/gallery)
  add_subdirectory(tools/compare)
endif()
# mgl-mesh, the mesh thumbnailer (its render test needs the harness, added above).
add_subdirectory(tools/mesh)
if(MINIGL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MINIGL_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
add_subdirectory(docs)
