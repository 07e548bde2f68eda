# The encoders: the PNG writer and its deflate (checked against zlib's), the PNG check, video
# formats, and frames written and read back. The three that read images with OpenImageIO itself
# form encode_image_tests (IMAGEIO, tests/CMakeLists.txt says why).
ndrender_add_gtest(encode_tests
  adler32_test.cpp
  png_deflate_test.cpp
  png_row_filter_test.cpp
  png_small_encoder_test.cpp
  video_format_test.cpp)
# adler32_test, png_deflate_test and png_small_encoder_test check the project's deflate streams
# against zlib's inflate.
target_link_libraries(encode_tests PRIVATE ZLIB::ZLIB)
ndrender_add_gtest(encode_image_tests image_output_test.cpp png_structure_test.cpp
                   png_writer_test.cpp IMAGEIO)
# png_structure_test builds PNG files by hand (CRCs, zlib streams); png_writer_test compares the
# PNG writer with the OpenImageIO code it replaced (imageio/).
target_link_libraries(encode_image_tests PRIVATE ZLIB::ZLIB ndrender_imageio_oiio)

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
