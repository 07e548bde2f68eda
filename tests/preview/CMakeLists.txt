# `ndrender preview` over HTTP: URL, the two routes, 404 for everything else, reload on edit, the
# error line, Ctrl-C (preview_test.py); and in Debian's headless Chromium (tests/viewer/node/
# preview_check.mjs, the viewer checks' node and playwright-core): the page reloads on an edit at
# the frame shown, shows the error line over the last good picture, and fetches nothing else.
find_program(NDRENDER_PYTHON3_PREVIEW NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME CliPreviewServesReloadsAndStops
         COMMAND ${NDRENDER_PYTHON3_PREVIEW} ${CMAKE_CURRENT_SOURCE_DIR}/preview_test.py
                 $<TARGET_FILE:ndrender> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/preview)
set_tests_properties(CliPreviewServesReloadsAndStops PROPERTIES
                     PASS_REGULAR_EXPRESSION "preview: all checks passed" TIMEOUT 60
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

find_program(NODE node)
if(NODE)
  set(_node ${NODE})
else()
  set(_node /nonexistent/node-not-found-run-setup.sh--tests)
endif()
add_test(NAME PreviewBrowser
         COMMAND ${_node} ${PROJECT_SOURCE_DIR}/tests/viewer/node/preview_check.mjs
                 $<TARGET_FILE:ndrender> ${PROJECT_BINARY_DIR}/test_output/preview_browser)
set_tests_properties(PreviewBrowser PROPERTIES PASS_REGULAR_EXPRESSION "preview browser: passed"
                     TIMEOUT 120)
