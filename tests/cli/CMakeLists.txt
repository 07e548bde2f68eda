# CLI tests: the ndrender executable run as a user runs it. Each command's tests live in their own
# tests/cli/<command>.cmake, included here.
file(GLOB NDRENDER_CLI_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${NDRENDER_CLI_TEST_FILES})
  include(${f})
endforeach()
