# ndrender_lib holds all of the logic; the ndrender executable only turns argv into a call.
# Sources are collected per folder (one concept per file, .h beside its .cpp).
file(GLOB_RECURSE NDRENDER_LIB_SOURCES CONFIGURE_DEPENDS
     core/*.cpp math/*.cpp geometry/*.cpp scene/*.cpp render/*.cpp export/*.cpp farm/*.cpp cli/*.cpp
     experiment/*.cpp)

add_library(ndrender_lib STATIC ${NDRENDER_LIB_SOURCES})
target_include_directories(ndrender_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ndrender_lib PUBLIC JSON_DIAGNOSTICS=1 EIGEN_NO_AUTOMATIC_RESIZING)
# The version that render manifests record (render/render_manifest.h).
set_source_files_properties(render/render_manifest.cpp PROPERTIES
                            COMPILE_DEFINITIONS NDRENDER_VERSION="${PROJECT_VERSION}")
target_link_libraries(ndrender_lib
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
         OpenImageIO::OpenImageIO_Util TinyGLTF::TinyGLTF CLI11::CLI11 Threads::Threads
         ndrender_sanitizers
  PRIVATE PkgConfig::CAIRO PkgConfig::FREETYPE ndrender_warnings ZLIB::ZLIB)

add_executable(ndrender main.cpp)
target_link_libraries(ndrender PRIVATE ndrender_lib ndrender_warnings)

# The Python module links the same library into a shared object: position-independent code.
if(NDRENDER_BUILD_PYTHON)
  set_target_properties(ndrender_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()
