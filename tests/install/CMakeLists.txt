# The installed library from outside: cmake --install into a temporary prefix, an outside project
# built with find_package(ndrender CONFIG), the installed executable and Python package run from
# there (install_test.sh). Not under the sanitizers: the outside project would need their runtime.
if(NOT NDRENDER_SANITIZE)
  add_test(NAME InstallFindPackage
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test_output/install)
  set_tests_properties(InstallFindPackage PROPERTIES
                       PASS_REGULAR_EXPRESSION "install test: all checks passed" TIMEOUT 300)
endif()
