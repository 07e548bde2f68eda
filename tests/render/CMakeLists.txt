# Every *_test.cpp in this folder joins one program, render_tests (analytic tests of the
# projection, framing, rasteriser and image output, then the pipeline).
file(GLOB NDRENDER_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NDRENDER_RENDER_TESTS)
  ndrender_add_gtest(render_tests ${NDRENDER_RENDER_TESTS})
endif()
