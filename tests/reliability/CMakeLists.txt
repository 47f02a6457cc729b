# Reliability: the invalid-call sweep against Mesa (error_sweep*), generated from gl.xml
# for every command the library implements (the build's stubs.cpp says which are not).
# The generated cases and error_sweep.cpp are compiled twice, against miniGL's and
# Mesa's headers (mgl_add_scenes); the driver compares the two logs (tests/api/api_log).
set(SWEEP_GEN ${CMAKE_CURRENT_SOURCE_DIR}/gen_error_calls.py)
set(SWEEP_OUT ${CMAKE_CURRENT_BINARY_DIR}/error_calls.cpp)
add_custom_command(
  OUTPUT ${SWEEP_OUT}
  COMMAND ${Python3_EXECUTABLE} ${SWEEP_GEN} --xml ${MINIGL_GL_XML} ${MINIGL_GEN_EXTENSIONS}
          --stubs ${MINIGL_GENERATED_DIR}/stubs.cpp --out ${SWEEP_OUT}
  DEPENDS ${SWEEP_GEN} ${PROJECT_SOURCE_DIR}/tools/gen/gen_gl.py ${MINIGL_GL_XML} ${MINIGL_GENERATED_DIR}/stubs.cpp
  COMMENT "Generating the invalid-call sweep from gl.xml"
  VERBATIM)

find_package(Threads REQUIRED)
add_executable(reliability_tests
  $<TARGET_OBJECTS:mgl_catch_main>
  $<TARGET_OBJECTS:mgl_api_log>
  error_sweep_test.cpp)
mgl_add_scenes(reliability_tests error_sweep.cpp ${SWEEP_OUT})
target_link_libraries(reliability_tests PRIVATE Catch2::Catch2 Threads::Threads)
catch_discover_tests(reliability_tests TEST_PREFIX "reliability: ")

# Threads, context lifetimes, memory and extreme values: miniGL alone, through its context API. The
# [threads] cases are also what the ThreadSanitizer build runs (tools/setup.sh reliability).
add_executable(reliability_contexts
  $<TARGET_OBJECTS:mgl_catch_main>
  thread_test.cpp
  lifetime_test.cpp
  extremes_test.cpp
  findings_test.cpp)
target_link_libraries(reliability_contexts PRIVATE minigl_headers minigl_static Catch2::Catch2 Threads::Threads)
add_dependencies(reliability_contexts minigl_gl_header)
catch_discover_tests(reliability_contexts TEST_PREFIX "reliability: ")
