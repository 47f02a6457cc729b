# The gallery report in a browser (cmake -DCHROMIUM= -DOUT=report-dir -P check_browser.cmake),
# after gallery.report has written OUT: opens OUT/index.html in headless Chromium at
# 1400x900, as a user's first screen, and requires that the page logs nothing to the
# console (no script error, no image its check found broken) and that its image check
# counted every <img> of the page loaded with a size and none broken. The screenshot
# stays in OUT/screenshot.png, the artifact to look at.
if(NOT EXISTS ${OUT}/index.html)
  message(FATAL_ERROR "no ${OUT}/index.html: gallery.report writes it")
endif()
file(READ ${OUT}/index.html page)
string(REGEX MATCHALL "<img " images "${page}")
list(LENGTH images image_count)
string(RANDOM LENGTH 12 tag)
set(profile ${OUT}/../chromium-profile-${tag})
file(REMOVE ${OUT}/screenshot.png)
execute_process(
  COMMAND ${CHROMIUM} --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions
          --disable-background-networking --disable-component-update --disable-sync --single-process
          --enable-logging=stderr --v=0 --user-data-dir=${profile} --window-size=1400,900
          --dump-dom --screenshot=${OUT}/screenshot.png file://${OUT}/index.html
  RESULT_VARIABLE rc OUTPUT_VARIABLE dom ERROR_VARIABLE log TIMEOUT 120)
file(REMOVE_RECURSE ${profile})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromium exited with ${rc}:\n${log}")
endif()
string(REGEX MATCHALL "[^\n]*CONSOLE[^\n]*" console "${log}")
if(console)
  string(REPLACE ";" "\n" console "${console}")
  message(FATAL_ERROR "the page logged to the console:\n${console}")
endif()
if(NOT dom MATCHES "<html[^>]* data-images-ok=\"([0-9]+)\" data-images-bad=\"([0-9]+)\"")
  message(FATAL_ERROR "the page's image check did not run (no data-images-ok on <html>)")
endif()
set(ok ${CMAKE_MATCH_1})
set(bad ${CMAKE_MATCH_2})
if(NOT bad EQUAL 0 OR NOT ok EQUAL image_count OR image_count LESS 3)
  message(FATAL_ERROR "${ok} images loaded and ${bad} broken of the ${image_count} the page has")
endif()
if(NOT EXISTS ${OUT}/screenshot.png)
  message(FATAL_ERROR "chromium wrote no screenshot")
endif()
file(READ ${OUT}/screenshot.png signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "${OUT}/screenshot.png is not a PNG file")
endif()
message(STATUS "${ok} of ${image_count} images loaded, none broken, no console output; screenshot ${OUT}/screenshot.png")
