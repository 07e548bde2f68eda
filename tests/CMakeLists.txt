# The test tree mirrors renderer/: tests/math, tests/scene, tests/render, … Each folder has its
# own CMakeLists.txt and uses the two helpers below.

set(NDRENDER_SOURCE_DIR ${PROJECT_SOURCE_DIR})
include(GoogleTest)

# ndrender_add_gtest(<target> <sources>... [IMAGEIO] [ASAN_OPTIONS <options>]): one GoogleTest
# program, each TEST a ctest test, run with NDRENDER_SOURCE_DIR set (and ASAN_OPTIONS, if given, in
# place of tests/run_tests.sh's).
#
# Each TEST is a process of its own, and a process linked with OpenImageIO spends 0.37 s starting
# (0.63 s under ASan: the dynamic loader binding its 263 libraries; an empty program linked with
# it) — most of the suite's time. So only programs whose sources call
# OpenImageIO themselves (IMAGEIO) link it, with the image I/O module; the others link
# ndrender_lib alone and find the module as the ndrender executable does, beside themselves (a
# symbolic link to it, made when CMake configures), loading it on the first image read or write
# (encode/image_io.h).
function(ndrender_add_gtest target)
  cmake_parse_arguments(G "IMAGEIO" "ASAN_OPTIONS" "" ${ARGN})
  set(_asan "")
  if(G_ASAN_OPTIONS)
    set(_asan ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=set:${G_ASAN_OPTIONS}")
  endif()
  add_executable(${target} ${G_UNPARSED_ARGUMENTS})
  if(G_IMAGEIO)
    target_link_libraries(${target} PRIVATE ndrender_with_imageio)
  else()
    target_link_libraries(${target} PRIVATE ndrender_lib)
    add_dependencies(${target} ndrender_imageio)
    get_target_property(_module_dir ndrender_imageio LIBRARY_OUTPUT_DIRECTORY)
    set(_module ${CMAKE_SHARED_LIBRARY_PREFIX}ndrender_imageio${CMAKE_SHARED_LIBRARY_SUFFIX})
    file(CREATE_LINK ${_module_dir}/${_module} ${CMAKE_CURRENT_BINARY_DIR}/${_module} SYMBOLIC)
  endif()
  target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock ndrender_warnings)
  # Shared test helpers are included by their folder here: "render/test_scenes.h".
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${target} PRIVATE
    NDRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NDRENDER_BINARY_DIR="${PROJECT_BINARY_DIR}"
    NDRENDER_EXE="$<TARGET_FILE:ndrender>")
  add_dependencies(${target} ndrender)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "NDRENDER_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${_asan})
endfunction()

# The SVG and PDF rasterisers a test program runs (librsvg's rsvg-convert and poppler's pdftoppm
# and pdftocairo, which setup.sh --tests installs: poppler-utils), as NDRENDER_RSVG_CONVERT,
# NDRENDER_PDFTOPPM and NDRENDER_PDFTOCAIRO. A missing
# tool is a broken setup: the path names it, and the test fails saying so.
find_program(NDRENDER_RSVG_CONVERT_PROGRAM rsvg-convert)
find_program(NDRENDER_PDFTOPPM_PROGRAM pdftoppm)
find_program(NDRENDER_PDFTOCAIRO_PROGRAM pdftocairo)
function(ndrender_use_vector_rasterisers target)
  foreach(tool RSVG_CONVERT PDFTOPPM PDFTOCAIRO)
    if(NDRENDER_${tool}_PROGRAM)
      set(_path ${NDRENDER_${tool}_PROGRAM})
    else()
      set(_path /nonexistent/${tool}-not-found-run-setup.sh--tests)
    endif()
    target_compile_definitions(${target} PRIVATE NDRENDER_${tool}="${_path}")
  endforeach()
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

foreach(area core math geometry scene projection raster overlay vector encode output render export viewer
             farm cli experiment docs python install preview)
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
