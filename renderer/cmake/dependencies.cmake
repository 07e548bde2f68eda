# Every dependency comes from Debian 12's packages (renderer/tools/setup.sh installs them) and is
# used through its imported target only.

find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)

# Debian bookworm ships an OpenImageIO export that lists /usr/include/opencv4 as an include
# directory, although libopenimageio-dev does not pull in OpenCV. CMake then refuses to generate.
# Drop that one path (ndrender never includes OpenCV).
get_target_property(_ndrender_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_ndrender_oiio_includes)
  list(FILTER _ndrender_oiio_includes EXCLUDE REGEX "opencv4$")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
                        INTERFACE_INCLUDE_DIRECTORIES "${_ndrender_oiio_includes}")
endif()

find_package(Threads REQUIRED)
# zlib: the PNG frame check inflates the image data itself (encode/png_structure.h).
find_package(ZLIB REQUIRED)

# The Python module (renderer/python) and bench_python: Debian's interpreter, which has
# python3-numpy; a python3 earlier on PATH (a virtualenv, pyenv) may lack numpy or be another
# version. Pass -DPython3_EXECUTABLE=... to build for another. Found here, at the top, so that the
# imported targets are seen by renderer/python and tests/ alike.
if(NDRENDER_BUILD_PYTHON)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the ndrender module is for")
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

# cairo draws the SVG and PDF frames (vector/vector_frame_writer.h); Debian ships no CMake config
# for it, so it comes through pkg-config's imported target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# FreeType loads the overlay's font file for cairo (overlay/text_font.h).
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
# fontconfig finds the file of a scene's "font" family (overlay/font_family.h).
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
# libdeflate compresses the small PNG encoder's data (encode/png_small_encoder.h).
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# cpp-httplib serves `ndrender preview` (preview/preview_server.h); Debian's is a shared library
# with no CMake config.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

if(NDRENDER_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(NDRENDER_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
endif()
