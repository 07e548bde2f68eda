# overlay/: title, counter, axis glyph, legend and labels (cairo); LaTeX in text; font families.
ndrender_add_layer(overlay
  SOURCES
    arrow_marks.cpp
    label_placement.cpp
    font_family.cpp
    latex_cache.cpp
    latex_paths.cpp
    latex_typesetter.cpp
    overlay_layout.cpp
    overlay_prepare.cpp
    overlay_raster.cpp
    text_font.cpp
  PUBLIC ndrender::raster PkgConfig::CAIRO
  PRIVATE PkgConfig::FREETYPE PkgConfig::FONTCONFIG)
