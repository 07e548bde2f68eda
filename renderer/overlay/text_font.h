#pragma once
// text_font: the font of the overlay's text. By default DejaVu Sans (Debian package
// fonts-dejavu-core, which setup installs), loaded from its file through FreeType — not chosen
// by fontconfig, so that every machine draws the same glyphs and the golden frames hold. The file
// is /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf, or $NDRENDER_FONT when set. A scene's
// "font" names another family, whose file fontconfig finds (font_family.h).
//
// Raster frames and vector frames draw text through cairo with the same face and the same font
// options (grey anti-aliasing, no hinting, unhinted metrics), so the glyphs and their advances
// are the same in PNG, SVG and PDF (the PDF embeds the family's font under its name).

#include <cairo.h>

#include <string>

namespace ndr {

// The face of `family` ("": the default above), loaded once for the process (thread-safe);
// cairo keeps it alive. Throws Error (exit code of a missing dependency) naming the file and the
// package when the default cannot be loaded, and InputError (without a place) naming a family
// that fontconfig does not have.
cairo_font_face_t* overlay_font_face(const std::string& family = "");

// The path the default face is loaded from.
std::string overlay_font_path();

// Sets the face of `family`, `size_px` and the font options on `cr`.
void set_overlay_font(cairo_t* cr, double size_px, const std::string& family = "");

}  // namespace ndr
