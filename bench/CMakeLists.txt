# Benchmarks: miniGL against Mesa (OSMesa, llvmpipe) on the same GL code.
#   minigl-bench           both implementations in one process, alternating rounds
#   minigl-first-frame     one process start + context + first frame, miniGL only
#   mesa-first-frame       the same, Mesa only
#   minigl-profile         one workload through miniGL alone, for profilers
#   minigl-bench-launch    runs a program and reports its wall time, CPU time and peak memory
#   minigl-bandwidth       memset and memcpy bandwidth (the physical limit for clears)
#   run.sh                 the full run: the bench plain and with Mesa's malloc steady
#                          state, then the first-frame figures
# bench_side.cpp is compiled once per side. The Mesa copy must never see miniGL's
# include directories, so it gets only the system headers and PkgConfig::OSMESA.

# Each side's GLU for the NURBS workload: miniGL's, or Debian's libGLU (whose gl* calls
# reach the libOSMesa loaded before libGL).
pkg_check_modules(BENCH_GLU REQUIRED IMPORTED_TARGET glu)

add_library(minigl_bench_side_minigl OBJECT bench_side.cpp)
target_compile_definitions(minigl_bench_side_minigl PRIVATE MGL_BENCH_SIDE=minigl MGL_BENCH_SIDE_NAME="miniGL")
target_link_libraries(minigl_bench_side_minigl PRIVATE minigl_headers
                      INTERFACE $<LINK_ONLY:minigl_mesh> $<LINK_ONLY:minigl_glu_static>)

add_library(minigl_bench_side_mesa OBJECT bench_side.cpp)
target_compile_definitions(minigl_bench_side_mesa PRIVATE MGL_BENCH_SIDE=mesa MGL_BENCH_SIDE_NAME="Mesa")
target_link_libraries(minigl_bench_side_mesa PRIVATE PkgConfig::OSMESA
                      INTERFACE $<LINK_ONLY:minigl_mesh> PkgConfig::OSMESA PkgConfig::BENCH_GLU)

add_executable(minigl-bench bench_main.cpp)
target_link_libraries(minigl-bench PRIVATE minigl_bench_side_minigl minigl_bench_side_mesa minigl_static
                                           PkgConfig::OSMESA)

# The shared library for miniGL's first frame: what a program linked with -lminigl
# loads, as Mesa's is libOSMesa.so.
add_executable(minigl-first-frame first_frame.cpp)
target_compile_definitions(minigl-first-frame PRIVATE MGL_BENCH_SIDE=minigl)
target_link_libraries(minigl-first-frame PRIVATE minigl_bench_side_minigl minigl_shared)

add_executable(mesa-first-frame first_frame.cpp)
target_compile_definitions(mesa-first-frame PRIVATE MGL_BENCH_SIDE=mesa)
target_link_libraries(mesa-first-frame PRIVATE minigl_bench_side_mesa PkgConfig::OSMESA)

# miniGL alone, for perf and callgrind.
add_executable(minigl-profile profile.cpp)
target_link_libraries(minigl-profile PRIVATE minigl_bench_side_minigl minigl_static)

add_executable(minigl-bench-launch launch.cpp)

# memset/memcpy bandwidth: the physical limit beside the clear and fill figures.
find_package(Threads REQUIRED)
add_executable(minigl-bandwidth bandwidth.cpp)
target_link_libraries(minigl-bandwidth PRIVATE Threads::Threads)

# Only that it runs and prints ratios: there are no speed checks in tests.
if(MINIGL_BUILD_TESTS)
  add_test(NAME bench_smoke COMMAND minigl-bench --quick --size 64x48)
  set_tests_properties(bench_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "nurbs_trimmed +64x48 +[0-9.]+ +[0-9.]+ +[0-9.]+x.*minigl-bench: 43 results"
    FAIL_REGULAR_EXPRESSION "GL error|cannot create|unknown"
    TIMEOUT 120)
endif()
