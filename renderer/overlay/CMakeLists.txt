# overlay/: title, counter, axis glyph, legend and labels (cairo).
ndrender_add_layer(overlay
  SOURCES
    arrow_marks.cpp
    label_placement.cpp
    overlay_layout.cpp
    overlay_raster.cpp
    text_font.cpp
  PUBLIC ndrender::raster PkgConfig::CAIRO
  PRIVATE PkgConfig::FREETYPE)
