# mgl-compare: a GLUT program (or a built-in scene) through miniGL and through Mesa,
# compared (mgl_compare.cpp). It builds the user's program against miniglut and against
# miniglut_mesa, so it needs OSMesa; it links the harness and the built-in scenes, which
# live under tests/, so like the gallery it comes with the tests.
if(NOT TARGET mgl_harness OR NOT TARGET mgl_core_scenes OR NOT TARGET miniglut_mesa)
  message(STATUS "mgl-compare: not built (needs tests/harness, tests/scenes and miniglut_mesa)")
  return()
endif()

add_executable(mgl-compare mgl_compare.cpp image.cpp)
target_link_libraries(mgl-compare PRIVATE mgl_harness mgl_core_scenes PNG::PNG)
# The programs it builds must be linkable when they are compiled: depend on both GLUT layers.
add_dependencies(mgl-compare miniglut miniglut_mesa minigl_glu_shared minigl_shared)

# How to compile each side, read at run time. In the build tree: beside the executable,
# with the build tree's paths.
set(sanitize "")
if(MINIGL_SANITIZE)
  set(sanitize "-fsanitize=address,undefined")
endif()
set(GEN ${MINIGL_GENERATED_DIR})
set(mesa_lib_flags "-lOSMesa -lGLU -lpng -lstdc++ -lm -lpthread")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mgl-compare.conf CONTENT
"# mgl-compare: how to build a GLUT program against each side (build tree)
cc=${CMAKE_C_COMPILER}
cxx=${CMAKE_CXX_COMPILER}
minigl_cflags=-I${PROJECT_SOURCE_DIR}/include/minigl -I${GEN}/include -I${PROJECT_SOURCE_DIR}/include ${sanitize}
minigl_libs=$<TARGET_FILE:miniglut> $<TARGET_FILE:minigl_glu_shared> $<TARGET_FILE:minigl_shared> -Wl,-rpath,$<TARGET_FILE_DIR:miniglut>:$<TARGET_FILE_DIR:minigl_glu_shared>:$<TARGET_FILE_DIR:minigl_shared> -lm ${sanitize}
mesa_cflags=-I${PROJECT_BINARY_DIR}/src/glut/mesa_include ${sanitize}
mesa_libs=$<TARGET_FILE:miniglut_mesa> ${mesa_lib_flags} ${sanitize}
")

# Installed: @PREFIX@ is the directory above bin/, found at run time, so the prefix can move.
set(L ${CMAKE_INSTALL_LIBDIR})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/mgl-compare.installed.conf
"# mgl-compare: how to build a GLUT program against each side (installed)
cc=cc
cxx=c++
minigl_cflags=-I@PREFIX@/${CMAKE_INSTALL_INCLUDEDIR}/minigl -I@PREFIX@/${CMAKE_INSTALL_INCLUDEDIR} ${sanitize}
minigl_libs=-L@PREFIX@/${L} -Wl,-rpath,@PREFIX@/${L} -lminiglut -lminigl_glu -lminigl -lm ${sanitize}
mesa_cflags=-I@PREFIX@/${CMAKE_INSTALL_INCLUDEDIR}/minigl/mesa ${sanitize}
mesa_libs=@PREFIX@/${L}/minigl/libminiglut_mesa.a ${mesa_lib_flags} ${sanitize}
")
install(TARGETS mgl-compare RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mgl-compare.installed.conf DESTINATION ${CMAKE_INSTALL_DATADIR}/minigl
        RENAME mgl-compare.conf)
# The GLUT layer on Mesa, with its headers (GL/gl.h then comes from the system's Mesa).
install(TARGETS miniglut_mesa ARCHIVE DESTINATION ${L}/minigl)
install(DIRECTORY ${PROJECT_BINARY_DIR}/src/glut/mesa_include/GL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minigl/mesa)

# The tool's behaviour on programs of a user's (tests/): figures and files for a program
# that runs, and each failure message. Each test compiles one or two small programs twice.
set(T ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set(O ${CMAKE_CURRENT_BINARY_DIR}/test-output)
function(mgl_compare_test name rc expect)
  cmake_parse_arguments(P "" "" "FILES;ARGS" ${ARGN})
  add_test(NAME compare.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mgl-compare> -DOUT=${O}/${name} -DRC=${rc}
                   "-DEXPECT=${expect}" "-DARGS=${P_ARGS}" "-DFILES=${P_FILES}"
                   -P ${T}/expect.cmake)
  set_tests_properties(compare.${name} PROPERTIES LABELS compare)
endfunction()
mgl_compare_test(user_program 0
  "user_program \\(240x180\\): (exact|within \\+-1) \\(exact [0-9.]+%, \\+-1 100.000%.*render time \\(the whole run\\): miniGL [0-9.]+ ms, Mesa [0-9.]+ ms.*stdout: equal"
  ARGS ${T}/dir/user_program.c --frames 3 --events "@2 key r" -f "-DSPIN=30 -lm"
  FILES side_by_side.png minigl.png mesa.png "run.mesa.stdout:frame 1, angle 20\nkey r\nframe 2, angle 50"
        "summary.json:\"exact\": [0-9.e-]+, \"within1\": 1,.*\"psnr_db\": .*\"stdout_equal\": true")
mgl_compare_test(below_threshold 1
  "stdout: differs, line 1: miniGL \"renderer miniGL.*below --min-exact 99.5%"
  ARGS ${T}/bad/differs_on_mesa.c --min-exact 99.5
  FILES side_by_side.png "summary.json:\"verdict\": \"differs\".*\"coverage_mismatches\": [1-9]")
mgl_compare_test(does_not_compile 3
  "does_not_compile: does not build against miniGL \\(.* exited with status 1\\):.*does_not_compile.c:[0-9]+:[0-9]+: error:.*does not build against Mesa"
  ARGS ${T}/bad/does_not_compile.c)
mgl_compare_test(crashes_on_mesa 3
  "crashes_on_mesa: fails on Mesa: (crashed: killed by signal 11|exited with status [1-9]).*its stderr ends"
  ARGS ${T}/bad/crashes_on_mesa.c FILES "summary.json:\"minigl\": {\"built\": true, \"ran\": true")
mgl_compare_test(gl_error_pending 3
  "gl_error_pending: fails on miniGL: left a GL error pending.*GL_INVALID_VALUE.*display callback.*fails on Mesa: left a GL error pending"
  ARGS ${T}/bad/gl_error_pending.c)
mgl_compare_test(directory 0
  "\\[1/2\\] two_files +exact.*\\[2/2\\] user_program +(exact|within).*2 programs: [12] exact, [01] within \\+-1, 0 differ, 0 failed"
  ARGS ${T}/dir
  FILES two_files/side_by_side.png user_program/side_by_side.png "index.html:two_files/side_by_side.png"
        "report.json:\"programs\": 2, \"exact\": [12].*\"name\": \"two_files\"")
mgl_compare_test(scene 0 "smooth_triangle \\(64x48\\): (exact|within)"
  ARGS --scene smooth_triangle --size 64x48 FILES side_by_side.png summary.json)
