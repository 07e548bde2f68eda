#pragma once
// cairo_deleters: std::unique_ptr deleters for cairo's handles, shared by the files that draw with
// cairo (the overlay, the SVG and PDF writer, the experiment's plot), so that each handle is
// released on every path; and the check of a context after drawing.

#include <cairo.h>
#include <ndrender/core/error.h>

#include <string>

namespace ndr {

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};

struct CairoContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

struct CairoPatternDeleter {
  void operator()(cairo_pattern_t* p) const { cairo_pattern_destroy(p); }
};

// Throws an internal Error "drawing <what> failed: <cairo's reason>" when `cr` is in an error
// state (cairo had no memory for a surface, or was asked something impossible).
inline void throw_if_drawing_failed(cairo_t* cr, const char* what) {
  if (cairo_status(cr) == CAIRO_STATUS_SUCCESS) return;
  throw Error(ExitCode::kInternal, std::string("drawing ") + what +
                                       " failed: " + cairo_status_to_string(cairo_status(cr)));
}

}  // namespace ndr
