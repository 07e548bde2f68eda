ndrender_add_gtest(projection_tests
  projection_chain_test.cpp
  projection_threads_test.cpp
  schlegel_test.cpp
  stereographic_test.cpp
  trail_test.cpp)
