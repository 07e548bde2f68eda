ndrender_add_gtest(core_tests atomic_file_test.cpp error_test.cpp input_file_test.cpp srgb_test.cpp)
