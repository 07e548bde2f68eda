# Every *_test.cpp in this folder joins one program, render_tests (analytic tests of the
# projection, framing, rasteriser and image output, then the pipeline).
# The four that read frames back with OpenImageIO itself form render_image_tests (IMAGEIO,
# tests/CMakeLists.txt says why).
set(NDRENDER_RENDER_IMAGE_TESTS frame_files_test.cpp image_output_test.cpp png_structure_test.cpp
    png_writer_test.cpp)
list(TRANSFORM NDRENDER_RENDER_IMAGE_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
file(GLOB NDRENDER_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM NDRENDER_RENDER_TESTS ${NDRENDER_RENDER_IMAGE_TESTS})
if(NDRENDER_RENDER_TESTS)
  ndrender_add_gtest(render_tests ${NDRENDER_RENDER_TESTS})
  # adler32_test and png_deflate_test check the project's deflate against zlib's.
  target_link_libraries(render_tests PRIVATE ZLIB::ZLIB)
endif()
ndrender_add_gtest(render_image_tests ${NDRENDER_RENDER_IMAGE_TESTS} IMAGEIO)

# The golden-image tests (tests/golden/<case>/: a scene and its reference frames), as their own
# program so that `ctest -R Golden` selects them. Built from here because tests/CMakeLists.txt
# walks the folders that mirror renderer/.
ndrender_add_gtest(golden_tests ${CMAKE_CURRENT_SOURCE_DIR}/../golden/golden_test.cpp)

# frame_files_test and png_structure_test build PNG files by hand (CRCs, zlib streams);
# png_writer_test compares the PNG writer with the OpenImageIO code it replaced (imageio/).
target_link_libraries(render_image_tests PRIVATE ZLIB::ZLIB ndrender_imageio_oiio)

# The media that `render --video` writes, checked with ffprobe and decoded with ffmpeg (Debian's
# ffmpeg, installed by setup): video_media_test.py (mp4, webm, mov), gif_quality_test.py (the
# GIF's colours in CIEDE2000), and ciede2000.py's own check against Sharma et al.'s test data.
find_program(NDRENDER_PYTHON3_MEDIA NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT NDRENDER_PYTHON3_MEDIA)
  find_program(NDRENDER_PYTHON3_MEDIA NAMES python3 REQUIRED)
endif()
add_test(NAME Ciede2000SharmaData
         COMMAND ${NDRENDER_PYTHON3_MEDIA} ${CMAKE_CURRENT_SOURCE_DIR}/ciede2000.py)
set_tests_properties(Ciede2000SharmaData PROPERTIES PASS_REGULAR_EXPRESSION "\nok\n"
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
foreach(media video_media gif_quality)
  add_test(NAME MediaTest_${media}
           COMMAND ${NDRENDER_PYTHON3_MEDIA} ${CMAKE_CURRENT_SOURCE_DIR}/${media}_test.py
                   $<TARGET_FILE:ndrender> ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/test_output/media/${media})
  set_tests_properties(MediaTest_${media} PROPERTIES PASS_REGULAR_EXPRESSION "all checks passed"
                       FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 180
                       ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endforeach()
