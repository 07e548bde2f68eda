# Google Benchmark programs, one per file bench_<area>.cpp. Speed and memory targets are checked
# here, as ratios against a baseline measured in the same run (the README's Performance; every run in RESULTS.md).
file(GLOB NDRENDER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(NOT NDRENDER_BUILD_PYTHON)
  list(FILTER NDRENDER_BENCH_SOURCES EXCLUDE REGEX "bench_python\\.cpp$")
endif()
foreach(src ${NDRENDER_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ndrender_with_imageio benchmark::benchmark ndrender_warnings)
  target_compile_definitions(${name} PRIVATE NDRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# bench_render compares the rasteriser with cairo (Debian's libcairo2-dev) stroking the same
# segments, in the same run (PkgConfig::CAIRO: renderer/cmake/dependencies.cmake).
if(TARGET bench_render)
  target_link_libraries(bench_render PRIVATE PkgConfig::CAIRO)
endif()
# bench_faces compares the A-buffer's faces with cairo filling the same polygons.
if(TARGET bench_faces)
  target_link_libraries(bench_faces PRIVATE PkgConfig::CAIRO)
endif()

# bench_python embeds Debian's python3 and imports the module built in renderer/python.
if(TARGET bench_python)
  target_link_libraries(bench_python PRIVATE pybind11::embed)
  target_compile_definitions(bench_python PRIVATE NDRENDER_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
  add_dependencies(bench_python ndrender_python)
endif()

# bench_png measures the project's PNG writer against OpenImageIO's (the image I/O module's code,
# linked directly) and against libdeflate (Debian's libdeflate-dev, pkg-config), in one run.
if(TARGET bench_png)
  target_link_libraries(bench_png PRIVATE ndrender_imageio_oiio PkgConfig::LIBDEFLATE)
endif()

# cairo_frames: the cairo baseline of throughput_vs_cairo.sh, a whole process like `ndrender
# render` (no Google Benchmark). Linked with ndrender_lib alone, as the ndrender executable is, so
# neither process pays for loading OpenImageIO.
add_executable(cairo_frames cairo_frames.cpp)
target_link_libraries(cairo_frames PRIVATE ndrender_lib PkgConfig::CAIRO ndrender_warnings)
