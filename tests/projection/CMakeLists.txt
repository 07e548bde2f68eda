ndrender_add_gtest(projection_tests
  arc_curve_test.cpp
  projection_chain_test.cpp
  projection_threads_test.cpp
  schlegel_test.cpp
  trail_test.cpp)
