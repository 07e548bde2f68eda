# libFuzzer harnesses of every reader of untrusted input, built in the sanitizer pass only (clang,
# tests/run_tests.sh --sanitize): every object of ndrender_lib there already carries ASan, UBSan
# and libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link, renderer/cmake/
# warnings.cmake), so a fuzzer is its harness linked with -fsanitize=fuzzer against the same
# ndrender_lib — no third build.
#
# Each fuzzer is a ctest test that runs for NDRENDER_FUZZ_SECONDS (default 30) from a temporary
# copy of its seed corpus in corpus/<name>/ (run_fuzzer.sh); any crash, leak, sanitizer report,
# uncaught exception other than ndr::InputError, 10 s input or 6 GiB of memory fails it.

# <source name>:<ctest name>
set(NDRENDER_FUZZERS off:OffReader point_set:PointSetReader matrix:MatrixReader
    gaussian:GaussianReader rotation_keys:RotationKeysReader scene:SceneLoader
    sample_csv:SampleCsvReader png:PngCheck png_deflate:PngDeflate)

foreach(entry ${NDRENDER_FUZZERS})
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 name)
  list(GET entry 1 test)
  set(target ${name}_fuzzer)
  add_executable(${target} ${name}_fuzzer.cpp)
  target_link_libraries(${target} PRIVATE ndrender_with_imageio ndrender_warnings)
  target_compile_definitions(${target} PRIVATE NDRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  if(name STREQUAL "rotation_keys")
    # The keys reader is private to the CLI's interp command, so this harness runs the command.
    target_link_libraries(${target} PRIVATE ndrender_cli)
  endif()
  add_test(NAME Fuzz${test}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  # ctest's own limit: the fuzzing time plus start-up and the final merge. COST: ctest -j starts
  # the costliest tests first, and a fresh clone (CI) has no measured costs yet
  # (Testing/Temporary/CTestCostData.txt), so without it the fuzzers, added last, would start last
  # and the ninth would run alone at the end while the other core idled.
  set_tests_properties(Fuzz${test} PROPERTIES TIMEOUT 1800 LABELS fuzz COST 30)
endforeach()
