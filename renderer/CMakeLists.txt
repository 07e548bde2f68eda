# ndrender_lib holds all of the logic; the ndrender executable only turns argv into a call.
# Sources are collected per folder (one concept per file, .h beside its .cpp).
file(GLOB_RECURSE NDRENDER_LIB_SOURCES CONFIGURE_DEPENDS
     core/*.cpp math/*.cpp geometry/*.cpp scene/*.cpp projection/*.cpp raster/*.cpp overlay/*.cpp
     vector/*.cpp encode/*.cpp output/*.cpp compare/*.cpp render/*.cpp export/*.cpp cli/*.cpp
     experiment/*.cpp)
set(NDRENDER_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${NDRENDER_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${NDRENDER_INCLUDE_DIR}/ndrender SYMBOLIC)

add_library(ndrender_lib STATIC ${NDRENDER_LIB_SOURCES})
target_include_directories(ndrender_lib PUBLIC ${NDRENDER_INCLUDE_DIR})
target_compile_definitions(ndrender_lib PUBLIC JSON_DIAGNOSTICS=1 EIGEN_NO_AUTOMATIC_RESIZING)
# The version that render manifests record (output/render_manifest.h).
set_source_files_properties(output/render_manifest.cpp PROPERTIES
                            COMPILE_DEFINITIONS NDRENDER_VERSION="${PROJECT_VERSION}")
# Eigen's decompositions, compiled once for the whole project (math/eigen_decompositions.h): the
# longest translation unit of the library, so not in a unity batch, where it would make one batch
# the build's longest step; alone, it compiles beside the others.
set_source_files_properties(math/eigen_decompositions.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# No OpenImageIO here: it lives in the image I/O module below, loaded with dlopen on first use
# (encode/image_io.h), so that the executable starts without OIIO's 263 libraries; nor
# OpenImageIO_Util, which nothing here uses (core/parallel_for.h is the project's own). zlib: the
# PNG writer and the PNG check (encode/png_writer.h, encode/png_structure.h).
target_link_libraries(ndrender_lib
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
         TinyGLTF::TinyGLTF CLI11::CLI11 Threads::Threads ZLIB::ZLIB ${CMAKE_DL_LIBS}
         ndrender_sanitizers
  PRIVATE PkgConfig::CAIRO PkgConfig::FREETYPE ndrender_warnings)
# Position-independent: the image I/O module and the Python module link it into shared objects.
set_target_properties(ndrender_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The image I/O module, libndrender_imageio.so (renderer/imageio/): every call into OpenImageIO.
# Its code is a static library (which the benchmarks link directly) wrapped in a shared library
# whose one exported symbol is ndrender_image_io_api() (encode/image_io_api.h); the copies of
# ndrender_lib's objects inside it stay hidden (--exclude-libs). It is written beside the
# executable, where image_io() looks first.
file(GLOB NDRENDER_IMAGEIO_SOURCES CONFIGURE_DEPENDS imageio/*.cpp)
list(FILTER NDRENDER_IMAGEIO_SOURCES EXCLUDE REGEX "image_io_module\\.cpp$")
add_library(ndrender_imageio_oiio STATIC ${NDRENDER_IMAGEIO_SOURCES})
target_link_libraries(ndrender_imageio_oiio PUBLIC ndrender_lib OpenImageIO::OpenImageIO
                      PRIVATE ndrender_warnings)
set_target_properties(ndrender_imageio_oiio PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(ndrender_imageio SHARED imageio/image_io_module.cpp)
target_link_libraries(ndrender_imageio PRIVATE ndrender_imageio_oiio ndrender_warnings)
target_link_options(ndrender_imageio PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(ndrender_imageio PROPERTIES
  OUTPUT_NAME ndrender_imageio
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

add_executable(ndrender main.cpp)
target_link_libraries(ndrender PRIVATE ndrender_lib ndrender_warnings)
add_dependencies(ndrender ndrender_imageio)

# Programs of the test tree link the module (so image_io() finds it already loaded) and OIIO
# itself (the tests read images with it to check the project's own code).
add_library(ndrender_with_imageio INTERFACE)
target_link_libraries(ndrender_with_imageio INTERFACE ndrender_lib ndrender_imageio
                      OpenImageIO::OpenImageIO)
# Nothing in a test program calls the module by name (image_io() finds it with dlsym), so the
# linker's --as-needed would drop it: keep it.
target_link_options(ndrender_with_imageio INTERFACE "LINKER:--no-as-needed")

if(NDRENDER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
