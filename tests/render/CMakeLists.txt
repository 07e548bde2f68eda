# Every *_test.cpp in this folder joins one program, render_tests (analytic tests of the
# projection, framing, rasteriser and image output, then the pipeline).
file(GLOB NDRENDER_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER NDRENDER_RENDER_TESTS EXCLUDE REGEX "/frame_files_test\\.cpp$")
if(NDRENDER_RENDER_TESTS)
  ndrender_add_gtest(render_tests ${NDRENDER_RENDER_TESTS})
endif()

# The golden-image tests (tests/golden/<case>/: a scene and its reference frames), as their own
# program so that `ctest -R Golden` selects them. Built from here because tests/CMakeLists.txt
# walks the folders that mirror renderer/.
ndrender_add_gtest(golden_tests ${CMAKE_CURRENT_SOURCE_DIR}/../golden/golden_test.cpp)

# Frame files and their check (render/frame_files.h), as their own program: they read truncated
# PNGs on purpose, and under the sanitizers LeakSanitizer needs full allocation stacks to match the
# suppression of OpenImageIO's leak there (tests/lsan.supp); the fast unwinder loses it in
# libstdc++. Slow unwinding would cost the other render tests minutes.
set(_frame_files_env "")
if(NDRENDER_SANITIZE)
  set(_frame_files_env ASAN_OPTIONS "detect_leaks=1:abort_on_error=0:fast_unwind_on_malloc=0")
endif()
ndrender_add_gtest(frame_files_tests ${CMAKE_CURRENT_SOURCE_DIR}/frame_files_test.cpp
                   ${_frame_files_env})
