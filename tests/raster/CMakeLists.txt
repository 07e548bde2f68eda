ndrender_add_gtest(raster_tests
  face_transmittance_test.cpp
  framebuffer_test.cpp
  line_rasterizer_test.cpp
  stroke_transmittance_test.cpp)
