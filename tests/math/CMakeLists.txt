# Every *_test.cpp in this folder joins one program, math_tests.
file(GLOB NDRENDER_MATH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NDRENDER_MATH_TESTS)
  ndrender_add_gtest(math_tests ${NDRENDER_MATH_TESTS})
endif()

# The AVX2 dense kernels share no symbol with the baseline (math/dense_kernels.h).
add_test(NAME DenseKernelsAvx2SharesNoSymbol
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/dense_kernels_symbols.sh
                 "$<TARGET_OBJECTS:ndrender_math>"
         COMMAND_EXPAND_LISTS)
set_tests_properties(DenseKernelsAvx2SharesNoSymbol PROPERTIES PASS_REGULAR_EXPRESSION "^ok|nothing to check")
