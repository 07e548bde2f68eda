# The library, one static library per pipeline stage (renderer/README.md), each an imported-style
# target ndrender::<stage> whose headers are included as <ndrender/<stage>/<file>.h>. The build
# points build/include/ndrender at this folder; `cmake --install` copies the headers to
# include/ndrender/ and installs ndrenderConfig.cmake, so another project can write
# find_package(ndrender CONFIG) and link ndrender::math, ndrender::render, ….
#
#   core → math → geometry → scene → projection → raster → overlay, encode → vector → output
#        → render → compare, export, experiment;   cli/ and main.cpp: the ndrender executable
set(NDRENDER_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${NDRENDER_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${NDRENDER_INCLUDE_DIR}/ndrender SYMBOLIC)

include(cmake/layers.cmake)
foreach(layer core math geometry scene projection raster overlay encode vector output render
              compare export experiment)
  add_subdirectory(${layer})
endforeach()

# Every layer at once, for the tests, the benchmarks and the Python module.
add_library(ndrender_lib INTERFACE)
target_link_libraries(ndrender_lib INTERFACE ${NDRENDER_LAYERS})
add_library(ndrender::ndrender ALIAS ndrender_lib)

# The image I/O module, libndrender_imageio.so (imageio/): every call into OpenImageIO. Its code is
# a static library (which the benchmarks link directly) wrapped in a shared library whose one
# exported symbol is ndrender_image_io_api() (encode/image_io_api.h); the copies of the layers'
# objects inside it stay hidden (--exclude-libs). It is written beside the executable, where
# image_io() looks first (encode/image_io.h).
add_library(ndrender_imageio_oiio STATIC
  imageio/atomic_image_output.cpp
  imageio/oiio_frame_writer.cpp
  imageio/oiio_gif_writer.cpp
  imageio/oiio_image_reader.cpp
  imageio/oiio_message.cpp)
target_link_libraries(ndrender_imageio_oiio PUBLIC ndrender::encode OpenImageIO::OpenImageIO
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

# No OpenImageIO in the executable: it loads the module with dlopen on first use, so that it
# starts without OIIO's 263 libraries.
add_subdirectory(preview)
add_subdirectory(cli)
add_executable(ndrender main.cpp)
target_link_libraries(ndrender PRIVATE ndrender_cli ndrender_warnings)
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

include(cmake/install.cmake)
