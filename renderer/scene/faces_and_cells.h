#pragma once
// FacesAndCells: what an object draws beyond its edges and vertices. With face_opacity > 0 its
// 2-faces (a polytope's, an OFF file's, a mesh's "faces"); with any cell key (cell_colors,
// cell_shrink, cells) its cells instead, each a copy shrunk toward its centroid
// (geometry/shrunk_cells.h) in its own colour, which replace the object's mesh. The faces drawn
// are counted against kMaxFaces and the memory limit (scene_limits.h) before they are built.

#include <ndrender/scene/build_state.h>
#include <ndrender/scene/scene.h>

#include <optional>

namespace ndr {

// Whether the style asks for the object's cells.
bool draws_cells(const std::optional<StyleDescription>& sd);
// Builds o's faces or cells, as the style asks; adds them to state.total_faces.
// Faces and cells are also built for "cull": "back" (the facets it culls; dim 3 or 4 only).
void faces_and_cells(BuildState& state, const ObjectDescription& od, SceneObject& o);
// A warning for each object whose "hidden" hides nothing: no object of the scene draws faces.
void hidden_line_warnings(BuildState& state, const Scene& scene);

}  // namespace ndr
