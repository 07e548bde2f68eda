ndrender_add_gtest(geometry_tests
  polytopes_test.cpp
  gaussian_ellipsoid_template_test.cpp
  off_reader_test.cpp
  point_set_reader_test.cpp
  point_columns_reader_test.cpp
  polytope_faces_test.cpp
  polytope_section_test.cpp)
