# The installed package, used as a project outside this tree would use it: CTest runs
# install_test.sh in three steps sharing one prefix under the build tree (a fixture).
# It installs whatever this build has built, so it runs after the build, like all tests.
set(MINIGL_INSTALL_TEST_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(MINIGL_INSTALL_TEST_ENV
  BUILD_DIR=${PROJECT_BINARY_DIR}
  SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
  WORK=${MINIGL_INSTALL_TEST_WORK}
  PYTHON=${Python3_EXECUTABLE}
  DEMOS_DIR=${PROJECT_SOURCE_DIR}/demos
  COMPARE_PNG=${PROJECT_SOURCE_DIR}/tests/glut/compare_png.py)
if(MINIGL_SANITIZE)
  list(APPEND MINIGL_INSTALL_TEST_ENV "SANITIZE_FLAGS=-fsanitize=address,undefined")
endif()

# The glut step compares an installed-package build of demos/robot_arm.c with the demo's
# Mesa build from this tree, so it exists only where the demos are built.
set(install_steps install pkgconfig find_package tools)
if(MINIGL_BUILD_DEMOS)
  list(APPEND install_steps glut)
endif()
foreach(step ${install_steps})
  add_test(NAME install.${step} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${step})
  set_tests_properties(install.${step} PROPERTIES ENVIRONMENT "${MINIGL_INSTALL_TEST_ENV}" LABELS install)
endforeach()
set_tests_properties(install.install PROPERTIES FIXTURES_SETUP minigl_installed)
list(REMOVE_ITEM install_steps install)
list(TRANSFORM install_steps PREPEND install.)
set_tests_properties(${install_steps} PROPERTIES FIXTURES_REQUIRED minigl_installed)

# The dynamic symbol tables and the drop-in libraries, from the build tree.
foreach(step exports dropin)
  add_test(NAME install.${step} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${step})
  set_tests_properties(install.${step} PROPERTIES ENVIRONMENT "${MINIGL_INSTALL_TEST_ENV}" LABELS install)
endforeach()
