# minigl-gallery: the built-in gallery (every scene in tests/scenes/, both compilations
# carried by the INTERFACE target mgl_core_scenes) rendered through miniGL and Mesa
# into an HTML report. It needs the comparison harness and the scenes, which live under
# tests/, so it is built only with the tests on; the top-level CMakeLists.txt adds this
# directory after tests/.
if(NOT TARGET mgl_harness OR NOT TARGET mgl_core_scenes)
  message(STATUS "minigl-gallery: not built (needs tests/harness and tests/scenes: MINIGL_BUILD_TESTS=ON)")
  return()
endif()

add_executable(minigl-gallery gallery.cpp report.cpp)
target_link_libraries(minigl-gallery PRIVATE mgl_harness mgl_core_scenes)
target_compile_definitions(minigl-gallery PRIVATE
  MGL_EXPECTED_DIFFERENCES="${PROJECT_SOURCE_DIR}/tests/render/expected-differences.txt")

# Renders the whole gallery into the build tree and checks that the page and every
# image it shows exist. Agreement itself is asserted by the render tests.
add_test(NAME gallery.report
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:minigl-gallery> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake)
set_tests_properties(gallery.report PROPERTIES LABELS gallery FIXTURES_SETUP gallery_report)

# The same report in headless Chromium (Debian's chromium, tools/setup.sh installs it):
# no console errors, every image loaded, the first screen kept as report/screenshot.png.
find_program(MINIGL_CHROMIUM chromium)
if(MINIGL_CHROMIUM)
  add_test(NAME gallery.browser
           COMMAND ${CMAKE_COMMAND} -DCHROMIUM=${MINIGL_CHROMIUM} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_browser.cmake)
  set_tests_properties(gallery.browser PROPERTIES LABELS gallery FIXTURES_REQUIRED gallery_report)
else()
  message(STATUS "gallery.browser: not run (no chromium; tools/setup.sh deps installs it)")
endif()
