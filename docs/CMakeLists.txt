# The generated pages of docs/ (tools/gen/gen_docs.py), remade by every build into
# ${CMAKE_BINARY_DIR}/docs: the feature table from gl.xml, the GLU and GLUT headers, the
# stubs and the libraries' exports; the known differences from
# tests/render/expected-differences.txt. `cmake --build DIR --target update-docs` copies
# them into docs/ (and, given -DMINIGL_BENCH_CSV=file at configure time, the bench table
# of that `minigl-bench --csv` run into docs/performance.md).
set(gen ${PROJECT_SOURCE_DIR}/tools/gen/gen_docs.py)
set(out ${CMAKE_BINARY_DIR}/docs)
find_file(MINIGL_GLU_HEADER GL/glu.h PATHS /usr/include NO_DEFAULT_PATH)
find_file(MINIGL_FREEGLUT_STD_HEADER GL/freeglut_std.h PATHS /usr/include NO_DEFAULT_PATH)
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp)
set(pages)
if(MINIGL_GLU_HEADER AND MINIGL_FREEGLUT_STD_HEADER AND TARGET miniglut AND TARGET minigl_glu_shared)
  add_custom_command(OUTPUT ${out}/features.md
    COMMAND ${Python3_EXECUTABLE} ${gen} features --xml ${MINIGL_GL_XML} --stubs ${MINIGL_GENERATED_DIR}/stubs.cpp
            --src ${PROJECT_SOURCE_DIR}/src --glu-header ${MINIGL_GLU_HEADER} --glut-header ${MINIGL_FREEGLUT_STD_HEADER}
            --glu-lib $<TARGET_FILE:minigl_glu_shared> --glut-lib $<TARGET_FILE:miniglut> --out ${out}/features.md
    DEPENDS ${gen} ${MINIGL_GL_XML} ${MINIGL_GENERATED_DIR}/stubs.cpp ${sources} minigl_glu_shared miniglut
    COMMENT "Generating the feature table (docs/features.md)" VERBATIM)
  list(APPEND pages features.md)
else()
  message(STATUS "docs/features.md: not generated (needs Mesa's GL/glu.h and freeglut's GL/freeglut_std.h)")
endif()
add_custom_command(OUTPUT ${out}/known-differences.md
  COMMAND ${Python3_EXECUTABLE} ${gen} differences --in ${PROJECT_SOURCE_DIR}/tests/render/expected-differences.txt
          --out ${out}/known-differences.md
  DEPENDS ${gen} ${PROJECT_SOURCE_DIR}/tests/render/expected-differences.txt
  COMMENT "Generating docs/known-differences.md" VERBATIM)
list(APPEND pages known-differences.md)
set(outputs)
set(copies)
foreach(p ${pages})
  list(APPEND outputs ${out}/${p})
  list(APPEND copies COMMAND ${CMAKE_COMMAND} -E copy_if_different ${out}/${p} ${CMAKE_CURRENT_SOURCE_DIR}/${p})
endforeach()
add_custom_target(docs ALL DEPENDS ${outputs})

set(MINIGL_BENCH_CSV "" CACHE FILEPATH "A `minigl-bench --csv` output for update-docs to put into docs/performance.md")
if(MINIGL_BENCH_CSV)
  list(APPEND copies COMMAND ${Python3_EXECUTABLE} ${gen} performance --csv ${MINIGL_BENCH_CSV}
                             --doc ${CMAKE_CURRENT_SOURCE_DIR}/performance.md)
endif()
add_custom_target(update-docs ${copies} DEPENDS ${outputs} COMMENT "Copying the generated pages into docs/" VERBATIM)

if(MINIGL_BUILD_TESTS AND "features.md" IN_LIST pages)
  add_test(NAME docs.feature_table
           COMMAND ${CMAKE_COMMAND} -DPAGE=${out}/features.md -DSTUBS=${MINIGL_GENERATED_DIR}/stubs.cpp
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_features.cmake)
  set_tests_properties(docs.feature_table PROPERTIES LABELS docs)
endif()
