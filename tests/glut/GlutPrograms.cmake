# mglut_pair(NAME SOURCES file.c... [NEEDS_GLU] [DISABLED reason] [MIN_WITHIN1 percent]
#            [ENV VAR=value...] [ARGS arg...] [LABELS label...])
# A GLUT program built twice, unchanged: on miniglut (miniGL) as NAME and on
# miniglut_mesa (OSMesa) as NAME_mesa; the test glut.NAME runs both headless and
# compares their images (tests/glut/run_pair.sh). NEEDS_GLU: the program calls GLU, which
# miniGL has once minigl::glu exists; until then the test is registered disabled, as is
# any test given DISABLED with its reason (shown by ctest as "Not Run (Disabled)").
set(MGLUT_TEST_DIR ${CMAKE_CURRENT_LIST_DIR})
function(mglut_pair name)
  cmake_parse_arguments(P "NEEDS_GLU" "DISABLED;MIN_WITHIN1" "SOURCES;ENV;ARGS;LABELS" ${ARGN})
  set(reason "${P_DISABLED}")
  if(P_NEEDS_GLU AND NOT TARGET minigl::glu)
    set(reason "needs miniGL's GLU (minigl::glu), not built yet")
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/output)
  if(reason AND P_NEEDS_GLU AND NOT TARGET minigl::glu)
    # Without GLU the miniGL build cannot link: register the test, disabled.
    add_test(NAME glut.${name} COMMAND ${CMAKE_COMMAND} -E echo "${reason}")
  else()
    add_executable(${name} ${P_SOURCES})
    target_link_libraries(${name} PRIVATE miniglut m)
    add_executable(${name}_mesa ${P_SOURCES})
    target_link_libraries(${name}_mesa PRIVATE miniglut_mesa m)
    set(extra)
    if(P_MIN_WITHIN1)
      set(extra --min-within1 ${P_MIN_WITHIN1})
    endif()
    add_test(NAME glut.${name}
             COMMAND bash ${MGLUT_TEST_DIR}/run_pair.sh ${Python3_EXECUTABLE} ${MGLUT_TEST_DIR}/compare_png.py
                     ${out} ${name} $<TARGET_FILE:${name}> $<TARGET_FILE:${name}_mesa> ${extra} -- ${P_ARGS})
  endif()
  set_tests_properties(glut.${name} PROPERTIES LABELS "glut;${P_LABELS}" ENVIRONMENT "${P_ENV}")
  if(reason)
    set_tests_properties(glut.${name} PROPERTIES DISABLED TRUE)
    message(STATUS "glut.${name}: disabled: ${reason}")
  endif()
endfunction()
