# Every *_test.cpp in this folder joins one program, math_tests.
file(GLOB NDRENDER_MATH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NDRENDER_MATH_TESTS)
  ndrender_add_gtest(math_tests ${NDRENDER_MATH_TESTS})
endif()
