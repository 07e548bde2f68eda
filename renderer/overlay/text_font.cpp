#include <cairo-ft.h>
#include <ft2build.h>
#include <ndrender/overlay/text_font.h>
#include FT_FREETYPE_H

#include <ndrender/core/error.h>

#include <cstdlib>
#include <mutex>

namespace ndr {

namespace {

struct LoadedFont {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  cairo_font_face_t* cairo_face = nullptr;
  std::string failure;
};

// Loaded once and kept for the process: cairo holds the FT_Face for as long as its font face
// lives, which is until exit.
LoadedFont& font() {
  static LoadedFont loaded = [] {
    LoadedFont f;
    const std::string path = overlay_font_path();
    if (FT_Init_FreeType(&f.library) != 0) {
      f.failure = "FreeType did not start";
      return f;
    }
    if (FT_New_Face(f.library, path.c_str(), 0, &f.face) != 0) {
      f.failure = "cannot load the font '" + printable(path) +
                  "' for the overlay's text; install it with apt-get install -y "
                  "fonts-dejavu-core (or set NDRENDER_FONT to a TrueType file)";
      return f;
    }
    f.cairo_face = cairo_ft_font_face_create_for_ft_face(f.face, 0);
    if (cairo_font_face_status(f.cairo_face) != CAIRO_STATUS_SUCCESS)
      f.failure = "cairo cannot use the font '" + printable(path) + "'";
    return f;
  }();
  return loaded;
}

}  // namespace

std::string overlay_font_path() {
  if (const char* env = std::getenv("NDRENDER_FONT"); env && *env) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

cairo_font_face_t* overlay_font_face() {
  LoadedFont& f = font();
  if (!f.failure.empty()) throw Error(ExitCode::kOutputFailed, f.failure);
  return f.cairo_face;
}

void set_overlay_font(cairo_t* cr, double size_px) {
  cairo_set_font_face(cr, overlay_font_face());
  cairo_set_font_size(cr, size_px);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

}  // namespace ndr
