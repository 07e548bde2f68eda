# compare/: golden-image comparison.
ndrender_add_layer(compare
  SOURCES
    frame_comparison.cpp
    image_compare.cpp
    scene_comparison.cpp
  PUBLIC ndrender::render)
