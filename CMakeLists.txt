cmake_minimum_required(VERSION 3.20)
project(ndrender VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Reuse objects across build folders and clones (CI builds a fresh clone each time) when ccache
# exists (renderer/tools/setup.sh installs it): paths are hashed relative to the source folder and
# the build folder is left out of the hash, so two clones of one commit share every object.
find_program(NDRENDER_CCACHE ccache)
if(NDRENDER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_NOHASHDIR=true ${NDRENDER_CCACHE})
endif()

option(NDRENDER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NDRENDER_BUILD_BENCHMARKS "Build the Google Benchmark programs under tests/bench" ON)
# The glTF checks by the real tools (Khronos glTF-Validator and three.js under Node, Blender where
# installed; tests/export) and the programs gltf_fixture and gltf_expect that feed them. The
# sanitizer pass's quick part turns them off (renderer/tools/setup.sh --quick): it leaves those
# tests to the release pass, and would build the two programs for nothing.
option(NDRENDER_GLTF_TOOL_CHECKS "Add the glTF checks by the real tools and their programs" ON)
option(NDRENDER_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python module (renderer/python): release builds only. Under the sanitizers CPython would
# need an LD_PRELOAD of libasan, and LeakSanitizer reports CPython's own leaks.
option(NDRENDER_BUILD_PYTHON "Build the ndrender Python module (pybind11)" ON)
if(NDRENDER_SANITIZE)
  set(NDRENDER_BUILD_PYTHON OFF)
endif()

include(renderer/cmake/dependencies.cmake)
include(renderer/cmake/warnings.cmake)

add_subdirectory(renderer)
if(NDRENDER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
