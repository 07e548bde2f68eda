// viewer_overlay: the overlay's items and the layout's constants for the HTML viewer.
#include <ndrender/core/number_text.h>
#include <ndrender/export/json_object.h>
#include <ndrender/export/viewer_overlay.h>
#include <ndrender/overlay/overlay_layout.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/overlay_builder.h>

namespace ndr {
namespace {

using json = nlohmann::ordered_json;

json rgb(const LinearRgb& c) { return std::vector<float>{c.r, c.g, c.b}; }

json place_json(const OverlayPlacement& p) {
  return json_object(
      {{"anchor", static_cast<int>(p.anchor)}, {"dx", p.dx}, {"dy", p.dy}, {"size", p.size}});
}

json counter_json(const OverlayCounter& c) {
  json pieces = json::array();
  for (const CounterPiece& p : c.pieces) {
    switch (p.kind) {
      case CounterPiece::kText:
        pieces.push_back(p.text);
        break;
      case CounterPiece::kFrame:
        pieces.push_back(0);
        break;
      case CounterPiece::kFrames:
        pieces.push_back(1);
        break;
      case CounterPiece::kTime:
        pieces.push_back(2);
        break;
    }
  }
  return json_object({{"place", place_json(c.place)}, {"pieces", pieces}});
}

json color_bar_json(const Scene& scene, const OverlayColorBar& b) {
  const ColorKey& key = scene.objects[b.object].color_key;
  if (!key.map) return nullptr;
  json colors = json::array();
  constexpr int kSamples = 128;
  for (int i = 0; i < kSamples; ++i)
    colors.push_back(rgb(sample_color_map(*key.map, double(i) / (kSamples - 1))));
  const double values[3] = {key.high, 0.5 * (key.low + key.high), key.low};
  return json_object(
      {{"place", place_json(b.place)},
       {"length", b.length},
       {"label", b.label},
       {"ticks", std::vector<std::string>{number_text(values[0], 3), number_text(values[1], 3),
                                          number_text(values[2], 3)}},
       {"colors", colors}});
}

}  // namespace

json viewer_overlay(const Scene& scene) {
  const Overlay& ov = scene.overlay;
  json out = json_object({{"font_size", overlay_font_size(scene)},
                          {"margin", ov.margin},
                          {"k", ov.pixel_scale},
                          {"color", rgb(overlay_text_color(scene))}});
  if (ov.title)
    out["title"] = json_object({{"place", place_json(ov.title->place)}, {"text", ov.title->text}});
  if (ov.counter) out["counter"] = counter_json(*ov.counter);
  if (ov.axes) {
    out["axes"] = json_object({{"place", place_json(ov.axes->place)},
                               {"length", ov.axes->length},
                               {"object", ov.axes->object},
                               {"names", ov.axes->names}});
  }
  if (ov.legend) {
    json entries = json::array();
    for (const LegendEntry& e : legend_entries(scene))
      entries.push_back(json_object({{"text", e.text}, {"color", rgb(e.color)}}));
    out["legend"] = json_object({{"place", place_json(ov.legend->place)}, {"entries", entries}});
  }
  if (ov.color_bar) out["color_bar"] = color_bar_json(scene, *ov.color_bar);
  return out;
}

}  // namespace ndr
