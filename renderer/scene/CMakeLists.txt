# scene/: the scene file: its description, parser, key table, builder and the built Scene.
ndrender_add_layer(scene
  SOURCES
    color_map.cpp
    color_map_tables.cpp
    motion_builder.cpp
    object_faces.cpp
    overlay_builder.cpp
    overlay_text.cpp
    pixel_scale.cpp
    plane_rotation.cpp
    point_data_style.cpp
    scene_builder.cpp
    scene_keys.cpp
    scene_limits.cpp
    scene_loader.cpp
    scene_parser.cpp
    scene_summary.cpp
    shape_type.cpp
    tour.cpp
  PUBLIC ndrender::geometry ndrender::math)
