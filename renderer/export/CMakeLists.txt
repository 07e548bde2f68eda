# export/: glTF, POV-Ray and the HTML viewer.

# The viewer's page (renderer/viewer/) as a generated source (cmake/embed_viewer.cmake).
file(GLOB NDRENDER_VIEWER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/renderer/viewer/*)
set(NDRENDER_VIEWER_PAGE ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp)
add_custom_command(
  OUTPUT ${NDRENDER_VIEWER_PAGE}
  COMMAND ${CMAKE_COMMAND} -DVIEWER_DIR=${PROJECT_SOURCE_DIR}/renderer/viewer
          -DOUTPUT=${NDRENDER_VIEWER_PAGE} -P ${PROJECT_SOURCE_DIR}/renderer/cmake/embed_viewer.cmake
  DEPENDS ${NDRENDER_VIEWER_FILES} ${PROJECT_SOURCE_DIR}/renderer/cmake/embed_viewer.cmake
  COMMENT "Embedding the HTML viewer (renderer/viewer/)"
  VERBATIM)

ndrender_add_layer(export
  SOURCES
    base64.cpp
    face_drawing.cpp
    gltf_exporter.cpp
    gltf_writer.cpp
    html_exporter.cpp
    off_export.cpp
    polygon_triangulation.cpp
    pov_camera.cpp
    pov_exporter.cpp
    pov_scene_writer.cpp
    povray_runner.cpp
    viewer_blob.cpp
    viewer_data.cpp
    viewer_motion.cpp
    viewer_overlay.cpp
    view_3d.cpp
    ${NDRENDER_VIEWER_PAGE}
  PUBLIC ndrender::output nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF ndrender::overlay)
# The generated page is a byte array: no unity batch for it.
set_source_files_properties(${NDRENDER_VIEWER_PAGE} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# nlohmann/json's error messages name the JSON pointer of the value (the glTF writer's).
target_compile_definitions(ndrender_export PUBLIC JSON_DIAGNOSTICS=1)
