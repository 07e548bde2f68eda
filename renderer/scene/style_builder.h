#pragma once
// StyleBuilder: an object's "style" and "trails" → ObjectStyle and Trail (scene.h), every value
// checked against its key (scene_key_table.h) and every colour's sRGB components against 0 … 1;
// and the colours per vertex, edge and face: an OFF file's, then the scene's per_vertex_colors and
// per_edge_colors, which win.

#include <ndrender/geometry/off_reader.h>
#include <ndrender/scene/scene.h>
#include <ndrender/scene/scene_description.h>

#include <optional>

namespace ndr {

ObjectStyle style(const std::optional<StyleDescription>& sd);
Trail trail(const TrailDescription& td, Eigen::Index vertex_count);
// `file`: the OFF file's colours (empty for other shapes). Objects that draw their cells use
// neither: the shrunk cells replace the mesh, and cell_colors colour them.
void per_element_colors(const ShapeDescription& shape, const ObjectDescription& od,
                        const OffPolytope& file, SceneObject& o);

}  // namespace ndr
