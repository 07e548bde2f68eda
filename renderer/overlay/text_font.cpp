#include <cairo-ft.h>
#include <ft2build.h>
#include <ndrender/overlay/text_font.h>
#include FT_FREETYPE_H

#include <ndrender/core/error.h>
#include <ndrender/overlay/font_family.h>

#include <cstdlib>
#include <map>
#include <mutex>

namespace ndr {

namespace {

struct LoadedFont {
  FT_Face face = nullptr;
  cairo_font_face_t* cairo_face = nullptr;
  std::string failure;
  bool unknown_family = false;
};

FT_Library library() {
  static FT_Library lib = [] {
    FT_Library l = nullptr;
    return FT_Init_FreeType(&l) == 0 ? l : nullptr;
  }();
  return lib;
}

LoadedFont load(const std::string& path, int index) {
  LoadedFont f;
  if (!library()) {
    f.failure = "FreeType did not start";
    return f;
  }
  if (FT_New_Face(library(), path.c_str(), index, &f.face) != 0) {
    f.failure = "cannot load the font '" + printable(path) +
                "' for the overlay's text; install it with apt-get install -y "
                "fonts-dejavu-core (or set NDRENDER_FONT to a TrueType file)";
    return f;
  }
  f.cairo_face = cairo_ft_font_face_create_for_ft_face(f.face, 0);
  if (cairo_font_face_status(f.cairo_face) != CAIRO_STATUS_SUCCESS)
    f.failure = "cairo cannot use the font '" + printable(path) + "'";
  return f;
}

// Loaded once per family and kept for the process: cairo holds the FT_Face for as long as its
// font face lives, which is until exit.
const LoadedFont& font(const std::string& family) {
  static std::mutex mutex;
  static std::map<std::string, LoadedFont> fonts;
  const std::lock_guard lock(mutex);
  if (const auto it = fonts.find(family); it != fonts.end()) return it->second;
  LoadedFont f;
  if (family.empty()) {
    f = load(overlay_font_path(), 0);
  } else if (const auto file = find_font_family(family)) {
    f = load(file->path, file->index);
  } else {
    f.unknown_family = true;
    f.failure = "the font family \"" + printable(family) +
                "\" is not installed (fontconfig has no such family); expected one that "
                "`fc-list : family` lists, e.g. \"DejaVu Serif\"";
  }
  return fonts.emplace(family, f).first->second;
}

}  // namespace

std::string overlay_font_path() {
  if (const char* env = std::getenv("NDRENDER_FONT"); env && *env) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

cairo_font_face_t* overlay_font_face(const std::string& family) {
  const LoadedFont& f = font(family);
  if (f.unknown_family) throw InputError(f.failure);
  if (!f.failure.empty()) throw Error(ExitCode::kOutputFailed, f.failure);
  return f.cairo_face;
}

void set_overlay_font(cairo_t* cr, double size_px, const std::string& family) {
  cairo_set_font_face(cr, overlay_font_face(family));
  cairo_set_font_size(cr, size_px);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

}  // namespace ndr
