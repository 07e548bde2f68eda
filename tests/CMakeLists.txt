# The test tree mirrors renderer/: tests/math, tests/scene, tests/render, … Each folder has its
# own CMakeLists.txt and uses the two helpers below.

set(NDRENDER_SOURCE_DIR ${PROJECT_SOURCE_DIR})
include(GoogleTest)

# ndrender_add_gtest(<target> <sources>... [ASAN_OPTIONS <options>]): one GoogleTest program,
# each TEST a ctest test, run with NDRENDER_SOURCE_DIR set (and ASAN_OPTIONS, if given, in place
# of tests/run_tests.sh's).
function(ndrender_add_gtest target)
  cmake_parse_arguments(G "" "ASAN_OPTIONS" "" ${ARGN})
  set(_asan "")
  if(G_ASAN_OPTIONS)
    set(_asan ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=set:${G_ASAN_OPTIONS}")
  endif()
  add_executable(${target} ${G_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PRIVATE ndrender_with_imageio GTest::gtest_main GTest::gmock
                                          ndrender_warnings)
  target_compile_definitions(${target} PRIVATE
    NDRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NDRENDER_BINARY_DIR="${PROJECT_BINARY_DIR}"
    NDRENDER_EXE="$<TARGET_FILE:ndrender>")
  add_dependencies(${target} ndrender)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "NDRENDER_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${_asan})
endfunction()

# ndrender_add_cli_test(<name> PASS <regex> [EXIT_CODE <n>] ARGS <args>...):
# runs the ndrender executable as a user would and checks what it prints (stdout and stderr) and,
# with EXIT_CODE, its exit status (through tests/cli/expect_exit.sh).
function(ndrender_add_cli_test name)
  cmake_parse_arguments(T "" "PASS;EXIT_CODE" "ARGS" ${ARGN})
  if(DEFINED T_EXIT_CODE)
    add_test(NAME ${name}
             COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh ${T_EXIT_CODE}
                     $<TARGET_FILE:ndrender> ${T_ARGS}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME ${name} COMMAND $<TARGET_FILE:ndrender> ${T_ARGS}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${T_PASS}")
endfunction()

# Tests that guard against a hang (a FIFO read forever, a parser that never ends, work that the
# cost model should refuse first) have short timeouts; under the sanitizers everything runs about
# ten times slower, so those timeouts are multiplied by this (the hang they catch is unbounded).
set(NDRENDER_HANG_TIMEOUT_FACTOR 1)
if(NDRENDER_SANITIZE)
  set(NDRENDER_HANG_TIMEOUT_FACTOR 10)
endif()

foreach(area core math geometry scene render export farm cli experiment docs python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The fuzzers need clang's libFuzzer and the sanitizer pass's instrumented objects.
if(NDRENDER_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_subdirectory(fuzz)
elseif(NDRENDER_SANITIZE)
  message(STATUS "tests/fuzz: skipped (the fuzzers need clang; renderer/tools/setup.sh --sanitize uses it)")
endif()

if(NDRENDER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Every C++ file follows .clang-format (clang-format 14); CI runs this with the rest.
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/tests/check_format.sh)
