# `cmake --install build [--prefix P]`:
#   P/bin/ndrender                         the executable
#   P/lib/ndrender/libndrender_imageio.so  the image I/O module, where the executable looks for it
#                                          (../lib/ndrender from its own folder, encode/image_io.h)
#   P/lib/libndrender_<stage>.a            the layers, with P/include/ndrender/<stage>/*.h
#   P/lib/cmake/ndrender/                  ndrenderConfig.cmake: find_package(ndrender CONFIG)
#                                          gives ndrender::<stage> and ndrender::ndrender
#   the Python package                     renderer/python/CMakeLists.txt
# (tests/install checks all of it from an outside project.)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS ndrender RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS ndrender_imageio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ndrender
        COMPONENT runtime)

install(TARGETS ${NDRENDER_LAYERS} ndrender_lib EXPORT ndrenderTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
foreach(layer ${NDRENDER_LAYERS})
  string(REPLACE "ndrender_" "" stage ${layer})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ndrender/${stage} COMPONENT development
          FILES_MATCHING PATTERN "*.h")
endforeach()
set_target_properties(ndrender_lib PROPERTIES EXPORT_NAME ndrender)

set(NDRENDER_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ndrender)
install(EXPORT ndrenderTargets NAMESPACE ndrender:: DESTINATION ${NDRENDER_CONFIG_DIR}
        COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/ndrenderConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ndrenderConfig.cmake
                              INSTALL_DESTINATION ${NDRENDER_CONFIG_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ndrenderConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ndrenderConfig.cmake
              ${PROJECT_BINARY_DIR}/ndrenderConfigVersion.cmake
        DESTINATION ${NDRENDER_CONFIG_DIR} COMPONENT development)
