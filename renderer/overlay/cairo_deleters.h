#pragma once
// cairo_deleters: std::unique_ptr deleters for cairo's handles, shared by the files that draw with
// cairo (the overlay, the SVG and PDF writer), so that each handle is released on every path.

#include <cairo.h>

namespace ndr {

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};

struct CairoContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

}  // namespace ndr
