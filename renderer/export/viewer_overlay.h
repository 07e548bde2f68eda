#pragma once
// viewer_overlay: the scene's overlay (scene/overlay.h) for the HTML viewer's page, which lays it
// out per frame as overlay/overlay_layout.h does (the same sizes, anchors, margins and colours;
// text measured by the browser in DejaVu Sans, the renderer's font): the font size s, the margin
// and the text colour as the renderer computes them, the title, the counter's pieces, the axis
// glyph, the legend's entries (scene/overlay_builder.h) and the colour bar's map (128 samples,
// linear light) and tick texts; the items the scene has none of are left out.

#include <ndrender/scene/scene.h>

#include <nlohmann/json.hpp>

namespace ndr {

nlohmann::ordered_json viewer_overlay(const Scene& scene);

}  // namespace ndr
