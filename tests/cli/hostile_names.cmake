# Every kind of line ndrender prints, with hostile names (control characters, ESC, BEL, U+202E,
# newlines, bytes that are not UTF-8) in the scene, its path, -o and the keys: stdout and stderr
# stay printable, one line each, every message under 1 000 characters (hostile_names.py).
find_program(NDRENDER_PYTHON3_CLI NAMES python3 REQUIRED)
add_test(NAME CliHostileNamesArePrintedPrintable
         COMMAND ${NDRENDER_PYTHON3_CLI} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_names.py
                 $<TARGET_FILE:ndrender> ${CMAKE_CURRENT_BINARY_DIR}/hostile_names_out)
set_tests_properties(CliHostileNamesArePrintedPrintable PROPERTIES
  PASS_REGULAR_EXPRESSION "printable in every run: check, still, .*interrupted" TIMEOUT 300)
