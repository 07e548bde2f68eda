# The ndrender Python package: a pybind11 extension (_core) built from the same ndrender_lib as the
# executable, and the pure-Python part beside it (ndrender/*.py). Both end up in
# ${PROJECT_BINARY_DIR}/python/ndrender/, so `PYTHONPATH=build/python python3 -c "import ndrender"`
# works right after the build, and `cmake --install build` copies the package where Debian's
# python3 finds it. `pip install .` and the wheel take the same folder (pyproject.toml, backend/).

# Python3 and pybind11 are found in renderer/cmake/dependencies.cmake (pinned to /usr/bin/python3).

set(NDRENDER_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/ndrender)

# NO_EXTRAS: no link-time optimisation (it would recompile every binding at link time; the calls
# into ndrender_lib are not inlined across the library boundary anyway) and no stripping.
pybind11_add_module(ndrender_python MODULE NO_EXTRAS
  module.cpp
  python_errors.cpp
  dict_scene.cpp
  numpy_arrays.cpp
  rotation_bindings.cpp
  gaussian_bindings.cpp
  scene_bindings.cpp)
set_target_properties(ndrender_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${NDRENDER_PYTHON_PACKAGE_DIR})
target_link_libraries(ndrender_python PRIVATE ndrender_lib ndrender_warnings)
target_compile_definitions(ndrender_python PRIVATE NDRENDER_VERSION="${PROJECT_VERSION}")
# The static library's own symbols stay inside the module (no clash with another extension that
# links Eigen or OpenImageIO code of another version).
target_link_options(ndrender_python PRIVATE -Wl,--exclude-libs,ALL)

# The pure-Python files, the type stubs and py.typed, copied next to the extension at build time.
file(GLOB NDRENDER_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ndrender/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/ndrender/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/ndrender/py.typed)
set(_copied "")
foreach(src ${NDRENDER_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${NDRENDER_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src}
                             ${NDRENDER_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${src} VERBATIM)
  list(APPEND _copied ${NDRENDER_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(ndrender_python_files ALL DEPENDS ${_copied})
add_dependencies(ndrender_python ndrender_python_files)

# The image I/O module (encode/image_io.h) beside _core.so, where image_io() looks first.
add_custom_command(TARGET ndrender_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different $<TARGET_FILE:ndrender_imageio>
                           ${NDRENDER_PYTHON_PACKAGE_DIR}/
                   VERBATIM)
add_dependencies(ndrender_python ndrender_imageio)

# Where `cmake --install` puts the package: below the prefix (default /usr/local), in the folder
# Debian's python3 searches for locally installed packages (lib/python3.X/dist-packages).
set(NDRENDER_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Install folder of the ndrender Python package, relative to the prefix")
install(TARGETS ndrender_python LIBRARY DESTINATION ${NDRENDER_PYTHON_INSTALL_DIR}/ndrender
        COMPONENT python)
install(FILES ${NDRENDER_PYTHON_SOURCES} DESTINATION ${NDRENDER_PYTHON_INSTALL_DIR}/ndrender
        COMPONENT python)
install(TARGETS ndrender_imageio LIBRARY DESTINATION ${NDRENDER_PYTHON_INSTALL_DIR}/ndrender
        COMPONENT python)
