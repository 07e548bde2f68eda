# The HTML viewer (ndrender export html) in a real browser: Debian's Chromium, headless, with
# SwiftShader's WebGL2, driven by playwright-core under node (tests/viewer/node, pinned by its
# package-lock.json; setup.sh --tests installs both). node/viewer_check.mjs says what each check
# does. Missing node or Chromium is a broken setup: the tests are still added and fail naming it.
find_program(NODE node)
if(NODE)
  set(_node ${NODE})
else()
  set(_node /nonexistent/node-not-found-run-setup.sh--tests)
endif()
foreach(check match pose tour drag brush offline)
  add_test(NAME ViewerBrowser.${check}
           COMMAND ${_node} ${CMAKE_CURRENT_SOURCE_DIR}/node/viewer_check.mjs ${check}
                   $<TARGET_FILE:ndrender> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/out/${check}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(ViewerBrowser.${check} PROPERTIES PASS_REGULAR_EXPRESSION "${check}: passed"
                       TIMEOUT 300)
endforeach()
