#pragma once
// collect_latex_sources: the overlay's LaTeX settings ("latex", "latex_preamble", "font") and
// every text of the scene that LaTeX typesets (scene/latex_text.h) — the title, the counter's
// format, the axis names, the colour bar's label, the legend's entries and the vertex labels —
// each checked and kept with the key it came from (Overlay::latex_texts), so that a LaTeX error
// found when the texts are typeset (overlay/latex_typesetter.h) names that key.

#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_description.h>

namespace ndr {

// After build_overlay. Throws InputError at the key of a text (or of the preamble) that the
// check refuses, or at "font" when it is empty or not printable.
void collect_latex_sources(const SceneDescription& description, Scene& scene);

}  // namespace ndr
