# export/: glTF and POV-Ray.
ndrender_add_layer(export
  SOURCES
    face_drawing.cpp
    gltf_exporter.cpp
    gltf_writer.cpp
    off_export.cpp
    polygon_triangulation.cpp
    pov_camera.cpp
    pov_exporter.cpp
    pov_scene_writer.cpp
    povray_runner.cpp
    view_3d.cpp
  PUBLIC ndrender::output nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF)

# nlohmann/json's error messages name the JSON pointer of the value (the glTF writer's).
target_compile_definitions(ndrender_export PUBLIC JSON_DIAGNOSTICS=1)
