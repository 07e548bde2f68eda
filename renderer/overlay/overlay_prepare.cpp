#include <ndrender/overlay/latex_typesetter.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/overlay/overlay_prepare.h>
#include <ndrender/overlay/text_font.h>
#include <ndrender/scene/latex_text.h>

#include <algorithm>

namespace ndr {

void prepare_overlay(const Scene& scene) {
  if (!scene.has_overlay()) return;
  const Overlay& ov = scene.overlay;
  try {
    overlay_font_face(ov.font);
  } catch (const InputError& e) {
    throw e.relocated(ov.font_where);
  }
  std::vector<LatexJob> jobs;
  for (const LatexSource& source : ov.latex_texts) {
    if (!source.counter) {
      jobs.push_back({source.text, source.where, source.what});
      continue;
    }
    const int frames = std::min(scene.animation.frame_count, kMaxPreparedCounterFrames);
    for (int f = 0; f < frames; ++f) {
      std::string text = overlay_counter_text(scene, f);
      if (is_latex_text(text, true)) jobs.push_back({std::move(text), source.where, source.what});
    }
  }
  typeset_latex(jobs, ov.latex_preamble);
}

}  // namespace ndr
