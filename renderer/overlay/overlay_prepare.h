#pragma once
// prepare_overlay: what a scene's overlay needs before its first frame, so that a problem stops
// the render before any frame is written and is reported once: the font family (text_font.h; an
// unknown one is an InputError at "font"), and every LaTeX text typeset, in one latex run
// (latex_typesetter.h): the scene's texts (Overlay::latex_texts) and the counter's text of each
// frame, for the first kMaxPreparedCounterFrames frames (a later frame's counter is typeset when
// it is drawn). `ndrender check` calls it too, so it reports LaTeX errors as render does.

#include <ndrender/scene/scene.h>

namespace ndr {

inline constexpr int kMaxPreparedCounterFrames = 2000;

// Throws InputError (an unknown font, a LaTeX error, LaTeX missing) or OutputError.
void prepare_overlay(const Scene& scene);

}  // namespace ndr
