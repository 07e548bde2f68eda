ndrender_add_gtest(core_tests atomic_file_test.cpp error_test.cpp input_file_test.cpp
  json_reader_test.cpp nearest_name_test.cpp parallel_for_test.cpp scratch_array_test.cpp
  srgb_test.cpp)
