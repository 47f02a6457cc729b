# Fuzzing the GL (and GLU and GLUT) command stream. The decoder (fuzz_stream.cpp and the command table
# gen_fuzz_calls.py writes from gl.xml for every implemented command) is compiled twice,
# against miniGL's and Mesa's headers, like the scenes.
#   fuzz_replay          every build: the corpus (tests/fuzz/corpus) as a regression test
#   minigl_fuzz          MINIGL_FUZZ=ON (clang): libFuzzer on miniGL alone, ASan+UBSan
#   minigl_fuzz_diff     MINIGL_FUZZ=ON: libFuzzer on Mesa and miniGL, flags miniGL errors
#   mesh_obj_fuzz        MINIGL_FUZZ=ON: libFuzzer on the OBJ reader (src/mesh)
# tools/setup.sh fuzz runs both for a bounded time; docs/reliability.md has the figures.
set(FUZZ_GEN ${CMAKE_CURRENT_SOURCE_DIR}/gen_fuzz_calls.py)
set(FUZZ_CALLS ${CMAKE_CURRENT_BINARY_DIR}/fuzz_calls.cpp)
add_custom_command(
  OUTPUT ${FUZZ_CALLS}
  COMMAND ${Python3_EXECUTABLE} ${FUZZ_GEN} --xml ${MINIGL_GL_XML} ${MINIGL_GEN_EXTENSIONS}
          --stubs ${MINIGL_GENERATED_DIR}/stubs.cpp --out ${FUZZ_CALLS}
  DEPENDS ${FUZZ_GEN} ${PROJECT_SOURCE_DIR}/tests/reliability/gen_error_calls.py
          ${PROJECT_SOURCE_DIR}/tools/gen/gen_gl.py ${MINIGL_GL_XML} ${MINIGL_GENERATED_DIR}/stubs.cpp
  COMMENT "Generating the fuzzers' command table from gl.xml"
  VERBATIM)

add_library(mgl_fuzz_stream INTERFACE)
mgl_add_scenes(mgl_fuzz_stream fuzz_stream.cpp ${FUZZ_CALLS})
# The side-independent parts, on miniGL's headers, compiled once for every fuzzer.
add_library(mgl_fuzz_minigl_only OBJECT fuzz_gaps.cpp fuzz_glut.cpp)
target_link_libraries(mgl_fuzz_minigl_only PRIVATE minigl_headers)
target_link_libraries(mgl_fuzz_stream INTERFACE $<TARGET_OBJECTS:mgl_fuzz_minigl_only>)
add_dependencies(mgl_fuzz_stream mgl_fuzz_minigl_only)
target_include_directories(mgl_fuzz_stream INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mgl_fuzz_stream INTERFACE minigl_headers)
# miniGL's GLU on miniGL's side (the "glu" operation); LINK_ONLY keeps its headers out of
# the Mesa side's compilation.
target_link_libraries(mgl_fuzz_stream INTERFACE $<LINK_ONLY:minigl_glu_static>)
# miniGL's GLUT (the "glut" operation), headless, on the same static miniGL as the stream.
target_link_libraries(mgl_fuzz_stream INTERFACE $<LINK_ONLY:miniglut_static>)

add_executable(fuzz_replay fuzz_replay.cpp fuzz_check.cpp)
target_link_libraries(fuzz_replay PRIVATE mgl_fuzz_stream)
add_test(NAME "fuzz: corpus replay" COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

if(MINIGL_FUZZ)
  add_executable(minigl_fuzz fuzz_minigl.cpp)
  add_executable(minigl_fuzz_diff fuzz_differential.cpp fuzz_check.cpp)
  foreach(t minigl_fuzz minigl_fuzz_diff)
    target_link_libraries(${t} PRIVATE mgl_fuzz_stream)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_executable(mesh_obj_fuzz fuzz_obj.cpp)
  target_link_libraries(mesh_obj_fuzz PRIVATE minigl_mesh)
  target_link_options(mesh_obj_fuzz PRIVATE -fsanitize=fuzzer)
endif()
