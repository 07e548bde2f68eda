# Project-wide compile settings live on INTERFACE targets, never in global flags.

add_library(ndrender_warnings INTERFACE)
target_compile_options(ndrender_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wno-sign-compare)

# ASan + UBSan. Two UBSan checks are left out because they triple GCC's compile time on this
# Eigen-heavy code (one command file: 26 s with them at -O1, 11 s without; 10 s for -O3 plain),
# and the suite runs under the sanitizers in CI: `alignment` (x86-64 loads tolerate misalignment,
# and Eigen asserts its own alignment requirements, which are on in this build) and `vptr` (the
# dynamic-type check; the only class hierarchy here is the error types).
#
# With clang (renderer/tools/setup.sh --sanitize uses clang++), every object also carries
# libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link): the fuzzers in tests/fuzz link
# these same objects with -fsanitize=fuzzer, and the other programs run as usual (the ASan runtime
# provides the coverage callbacks).
add_library(ndrender_sanitizers INTERFACE)
if(NDRENDER_SANITIZE)
  target_compile_options(ndrender_sanitizers INTERFACE -fsanitize=address,undefined
                                                       -fno-sanitize=alignment,vptr
                                                       -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(ndrender_sanitizers INTERFACE -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(ndrender_sanitizers INTERFACE -fsanitize=fuzzer-no-link)
  endif()
endif()
