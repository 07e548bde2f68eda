#pragma once
// text_font: the one font of the overlay's text, DejaVu Sans (Debian package fonts-dejavu-core,
// which setup installs), loaded from its file through FreeType — never chosen by fontconfig, so
// that every machine draws the same glyphs and the golden frames hold. The file is
// /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf, or $NDRENDER_FONT when set.
//
// Raster frames and vector frames draw text through cairo with the same face and the same font
// options (grey anti-aliasing, no hinting, unhinted metrics), so the glyphs and their advances
// are the same in PNG, SVG and PDF.

#include <cairo.h>

#include <string>

namespace ndr {

// The face, loaded once for the process (thread-safe); cairo keeps it alive. Throws Error (exit
// code of a missing dependency) naming the file and the package when it cannot be loaded.
cairo_font_face_t* overlay_font_face();

// The path the face is loaded from.
std::string overlay_font_path();

// Sets the face, `size_px` and the font options on `cr`.
void set_overlay_font(cairo_t* cr, double size_px);

}  // namespace ndr
