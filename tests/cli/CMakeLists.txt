# CLI tests: the ndrender executable run as a user runs it. Each command's tests live in their own
# tests/cli/<command>.cmake, included here.

# ndrender_add_one_line_test(<name> PASS <regex> EXIT_CODE <n> ARGS <args>...): like
# ndrender_add_cli_test, through expect_one_line.sh: the run must exit with <n> and write exactly
# one line to stderr, "ndrender: error: …", which the PASS regex then checks (stdout is dropped).
function(ndrender_add_one_line_test name)
  cmake_parse_arguments(T "" "PASS;EXIT_CODE" "ARGS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect_one_line.sh ${T_EXIT_CODE}
                   $<TARGET_FILE:ndrender> ${T_ARGS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${T_PASS}")
endfunction()

ndrender_add_gtest(cli_tests number_option_test.cpp message_test.cpp)
target_link_libraries(cli_tests PRIVATE ndrender_cli)

file(GLOB NDRENDER_CLI_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${NDRENDER_CLI_TEST_FILES})
  include(${f})
endforeach()
