# The pipeline's tests: one frame (FrameRenderer) and the animation, with the analytic render tests
# (a vertex at the centre of projection on the centre pixel, an edge of known length), colours from
# elements and OFF files, faces, and the frame reorder buffer.
ndrender_add_gtest(render_tests
  element_colors_test.cpp
  face_rendering_test.cpp
  frame_renderer_test.cpp
  frame_sequencer_test.cpp
  off_colors_test.cpp
  render_animation_test.cpp
  tour_reproducibility_test.cpp)

# The golden-image tests (tests/golden/<case>/: a scene and its reference frames), as their own
# program so that `ctest -R Golden` selects them. Built from here because tests/CMakeLists.txt
# walks the folders that mirror renderer/.
ndrender_add_gtest(golden_tests ${CMAKE_CURRENT_SOURCE_DIR}/../golden/golden_test.cpp)

# The same goldens with the portable kernels forced at run time (core/simd.h): the pictures of a
# build or CPU without SSE2 and AVX2 must match the same references.
add_test(NAME GoldenPortableKernels COMMAND golden_tests)
set_tests_properties(GoldenPortableKernels PROPERTIES ENVIRONMENT
                     "NDRENDER_SIMD=portable;NDRENDER_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                     PASS_REGULAR_EXPRESSION "kernels: portable" FAIL_REGULAR_EXPRESSION "FAILED")
