# Every *_test.cpp in this folder joins one program, render_tests (analytic tests of the
# projection, framing, rasteriser and image output, then the pipeline).
file(GLOB NDRENDER_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NDRENDER_RENDER_TESTS)
  ndrender_add_gtest(render_tests ${NDRENDER_RENDER_TESTS})
endif()

# The golden-image tests (tests/golden/<case>/: a scene and its reference frames), as their own
# program so that `ctest -R Golden` selects them. Built from here because tests/CMakeLists.txt
# walks the folders that mirror renderer/.
ndrender_add_gtest(golden_tests ${CMAKE_CURRENT_SOURCE_DIR}/../golden/golden_test.cpp)

# frame_files_test and png_structure_test build PNG files by hand (CRCs, zlib streams).
if(TARGET render_tests)
  target_link_libraries(render_tests PRIVATE ZLIB::ZLIB)
endif()
