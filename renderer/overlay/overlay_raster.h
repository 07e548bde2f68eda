#pragma once
// draw_overlay: the overlay's marks (overlay_layout.h) into a raster frame. Each mark is drawn by
// cairo, with the vector writer's code and font, into an A8 surface over the mark's box: that
// gives its coverage α_c per pixel (cairo's anti-aliasing, 8 bits). Over an opaque pixel the
// coverage is blended as SVG and PDF viewers blend it, in sRGB-encoded values (maths notes §16):
//   dst ← dec(a·α_c·enc(c) + (1 − a·α_c)·enc(dst))   per channel,
// with c the mark's linear colour and a its opacity (a colour bar: c from the colour map at the
// pixel row's centre), so thin text and LaTeX hairlines keep the weight they have in the SVG
// and the PDF (composited in linear light, a glyph's anti-aliased borders made dark text on white
// thinner and paler). Over a pixel that is not opaque (a transparent background) it is
// composited in linear light, src = (c · a · α_c, a · α_c) over dst, as the rasteriser's strokes
// are (framebuffer.h). So raster and vector text have the same glyphs in the same places and,
// over an opaque background, the same tone.

#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/raster/framebuffer.h>

#include <vector>

namespace ndr {

// Throws Error when cairo fails (it has no memory for a mark's surface).
void draw_overlay(const std::vector<OverlayMark>& marks, Framebuffer& framebuffer);

}  // namespace ndr
