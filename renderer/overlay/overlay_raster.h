#pragma once
// draw_overlay: the overlay's marks (overlay_layout.h) into a raster frame. Each mark is drawn by
// cairo, with the vector writer's code and font, into an A8 surface over the mark's box: that
// gives its coverage α_c per pixel (cairo's anti-aliasing, 8 bits). The coverage is then
// composited in linear light into the float framebuffer, as the rasteriser's strokes are
// (framebuffer.h): src = (c · a · α_c, a · α_c) over dst, with c the mark's linear colour and a its
// opacity (a colour bar: c from the colour map at the pixel row's centre). So raster and vector
// text have the same glyphs in the same places; only the blending space differs (viewers blend
// SVG and PDF in sRGB-encoded values).

#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/raster/framebuffer.h>

#include <vector>

namespace ndr {

// Throws Error when cairo fails (it has no memory for a mark's surface).
void draw_overlay(const std::vector<OverlayMark>& marks, Framebuffer& framebuffer);

}  // namespace ndr
