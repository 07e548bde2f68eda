# `ndrender preview` over HTTP: URL, the two routes, 404 for everything else, reload on edit, the
# error line, Ctrl-C (preview_test.py). The page itself is tested in the browser (tests/viewer).
find_program(NDRENDER_PYTHON3_PREVIEW NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME CliPreviewServesReloadsAndStops
         COMMAND ${NDRENDER_PYTHON3_PREVIEW} ${CMAKE_CURRENT_SOURCE_DIR}/preview_test.py
                 $<TARGET_FILE:ndrender> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/preview)
set_tests_properties(CliPreviewServesReloadsAndStops PROPERTIES
                     PASS_REGULAR_EXPRESSION "preview: all checks passed" TIMEOUT 60
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
