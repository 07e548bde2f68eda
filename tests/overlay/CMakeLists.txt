ndrender_add_gtest(overlay_tests overlay_test.cpp label_placement_test.cpp)

# LaTeX in text and font families: frames read back with OpenImageIO (IMAGEIO) and the SVG and PDF
# rasterised by rsvg-convert and pdftoppm, as tests/export's cross-check does.
ndrender_add_gtest(latex_tests latex_test.cpp ${PROJECT_SOURCE_DIR}/tests/export/image_masks.cpp
  IMAGEIO)
target_include_directories(latex_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/export)
ndrender_use_vector_rasterisers(latex_tests)
