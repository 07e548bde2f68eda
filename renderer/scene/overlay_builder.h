#pragma once
// build_overlay: the scene's "overlay" and the objects' "labels" (scene/overlay.h), checked:
// anchors, offsets and sizes in range, text through overlay_text.h, the counter's format parsed
// into pieces, axis names one per axis, the objects named by "object" present. Every error names
// the key's place in the file.

#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_description.h>

#include <vector>

namespace ndr {

// scene.objects must be built (their names, meshes and colour keys). Sets scene.overlay and each
// object's labels. Throws InputError.
void build_overlay(const SceneDescription& description, Scene& scene);

// The legend's entries, in order: each object's name and colour, or, for an object coloured by
// categories, each category and its colour.
struct LegendEntry {
  std::string text;
  LinearRgb color;
  int object = 0;
  int category = -1;  // -1: the object itself
};
std::vector<LegendEntry> legend_entries(const Scene& scene);

}  // namespace ndr
