# vector/: SVG and PDF frames (cairo).
ndrender_add_layer(vector
  SOURCES
    vector_frame_writer.cpp
  PUBLIC ndrender::encode
  PRIVATE ndrender::overlay PkgConfig::CAIRO)
