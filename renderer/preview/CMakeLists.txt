# preview/: `ndrender preview`'s web server and file watch. The executable's alone (like cli/):
# not installed as a layer, so the library's users need no HTTP library.
add_library(ndrender_preview STATIC
  preview_server.cpp
  scene_watch.cpp)
target_include_directories(ndrender_preview PUBLIC ${NDRENDER_INCLUDE_DIR})
target_link_libraries(ndrender_preview PUBLIC ndrender::core
                      PRIVATE PkgConfig::HTTPLIB ndrender_warnings ndrender_sanitizers)
