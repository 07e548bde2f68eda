ndrender_add_gtest(raster_tests
  dot_splats_test.cpp
  edge_pieces_test.cpp
  face_k_buffer_test.cpp
  face_transmittance_test.cpp
  facet_culling_test.cpp
  face_lighting_test.cpp
  fragment_buffer_test.cpp
  framebuffer_test.cpp
  hidden_lines_test.cpp
  line_rasterizer_test.cpp
  slice_tour_test.cpp
  stroke_transmittance_test.cpp)

# The dot splats against the reference with the portable kernels forced at run time (core/simd.h).
add_test(NAME DotSplatsPortableKernels COMMAND raster_tests --gtest_filter=DotSplats.*)
set_tests_properties(DotSplatsPortableKernels PROPERTIES ENVIRONMENT "NDRENDER_SIMD=portable"
                     FAIL_REGULAR_EXPRESSION "FAILED")
