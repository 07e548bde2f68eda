#include <ndrender/geometry/shrunk_cells.h>
#include <ndrender/scene/color_map.h>
#include <ndrender/scene/faces_and_cells.h>
#include <ndrender/scene/object_faces.h>
#include <ndrender/scene/scene_limits.h>
#include <ndrender/scene/scene_size_check.h>
#include <ndrender/scene/scene_value_check.h>

#include <algorithm>

namespace ndr {
namespace {

// Cells drawn without "face_opacity" (scenes/README.md, Faces and cells).
constexpr float kDefaultCellOpacity = 0.35f;

// The key that asks for cells, for messages.
SourceLocation cell_key_where(const StyleDescription& sd) {
  if (sd.cells) return sd.cells_where;
  if (sd.cell_colors) return sd.cell_colors_where;
  return sd.cell_shrink->where;
}

// The faces alone (face_opacity > 0), built by ensure_faces; a file's or a mesh's faces are
// counted by the same rule as a generated polytope's (which ensure_faces has checked before
// building them).
void plain_faces(BuildState& state, const SourceLocation& where, SceneObject& o) {
  if (o.mesh.faces.empty())
    state.warnings.push_back(where.to_string() + ": object '" + printable(o.name) +
                             "' has no faces, so face_opacity draws nothing; expected a polytope, "
                             "an OFF file with faces or a mesh with \"faces\"");
  const DrawnPolygons drawn = drawn_polygons(o.mesh);
  const std::string problem =
      o.faced_shape == FacedShape::kNone ? face_size_problem(drawn, state.total_faces, 0) : "";
  if (!problem.empty())
    fail(where, "object '" + printable(o.name) + "' has " + problem +
                    "; expected fewer faces, or face_opacity 0");
  state.total_faces += drawn.polygons;
}

// "cells": the listed cells, each once; without it every cell.
std::vector<std::uint32_t> chosen_cells(const StyleDescription& sd, std::size_t count) {
  std::vector<std::uint32_t> chosen;
  if (!sd.cells) {
    for (std::size_t c = 0; c < count; ++c) chosen.push_back(static_cast<std::uint32_t>(c));
    return chosen;
  }
  if (sd.cells->empty())
    fail(sd.cells_where, "\"cells\" is empty; expected at least one cell index");
  std::vector<bool> seen(count, false);
  for (const Located<long long>& c : *sd.cells) {
    const auto i = static_cast<std::size_t>(
        integer_in(c, 0, static_cast<long long>(count) - 1,
                   "a cell index 0 … " + std::to_string(count - 1) + " (the object has " +
                       std::to_string(count) + " cells)"));
    if (seen[i])
      fail(c.where, "cell " + std::to_string(i) + " is listed twice; expected each once");
    seen[i] = true;
    chosen.push_back(static_cast<std::uint32_t>(i));
  }
  return chosen;
}

// "cell_colors", or the Okabe–Ito palette without its black, which would vanish on a dark
// background.
std::vector<LinearRgb> cell_palette(const StyleDescription& sd) {
  std::vector<LinearRgb> palette;
  if (!sd.cell_colors) {
    palette = okabe_ito_palette();
    palette.pop_back();
    return palette;
  }
  if (sd.cell_colors->empty())
    fail(sd.cell_colors_where,
         "\"cell_colors\" is empty; expected a palette of colours, or one per cell");
  for (const Located<SrgbColor>& c : *sd.cell_colors) palette.push_back(checked_color(c));
  return palette;
}

// The shrunk copy's size, before it is built: each chosen cell's faces and corners (each corner
// a vertex and the start of an edge at most, an upper bound).
void check_shrunk_size(const BuildState& state, const SceneObject& o,
                       const std::vector<std::uint32_t>& chosen, const SourceLocation& where) {
  DrawnPolygons drawn;
  for (const std::uint32_t c : chosen)
    for (const std::uint32_t f : o.mesh.cells[c]) {
      drawn.polygons += 1;
      drawn.corners += static_cast<double>(o.mesh.faces[f].size());
    }
  check_size({state.total.vertices + drawn.corners, state.total.edges + drawn.corners}, state.dim,
             where, "with its shrunk cells, the objects so far have");
  const std::string problem = face_size_problem(drawn, state.total_faces, 0);
  if (!problem.empty()) fail(where, "the shrunk cells have " + problem + "; expected fewer cells");
}

void shrunk_cells(BuildState& state, const ObjectDescription& od, const SourceLocation& where,
                  SceneObject& o) {
  const StyleDescription& sd = *od.style;
  if (o.mesh.cells.empty())
    fail(where, "object '" + printable(o.name) +
                    "' has no cells; expected a polytope of dim ≥ 3, or an OFF file that "
                    "lists its cells (4OFF), for the cell keys");
  if (!od.trails.empty())
    fail(od.trails.front().where,
         "this object draws its cells, which replace its vertices by one shrunk copy per "
         "cell; expected no trails on it (put the trail on a second object without cell keys)");
  const std::vector<std::uint32_t> chosen = chosen_cells(sd, o.mesh.cells.size());
  const double shrink = value_or<double>(sd.cell_shrink, scene_key::kCellShrink);
  const std::vector<LinearRgb> palette = cell_palette(sd);
  check_shrunk_size(state, o, chosen, where);
  ShrunkCells shrunk = shrink_cells(o.mesh, chosen, shrink);
  o.mesh = std::move(shrunk.mesh);
  o.faced_shape = FacedShape::kNone;  // the faces and cells are built
  o.face_colors.clear();
  for (const std::uint32_t c : shrunk.face_cell)
    o.face_colors.push_back(palette[c % palette.size()]);
  if (!sd.face_opacity) o.style.face_opacity = kDefaultCellOpacity;
  state.total_faces += drawn_polygons(o.mesh).polygons;
}

// "cull": "back" culls the facets facing away from the first eye: a 3-D object's faces, a 4-D
// object's cells (scenes/README.md, Hidden lines and culling).
void check_culled_facets(const BuildState& state, const StyleDescription& sd,
                         const SceneObject& o) {
  const std::string what = "object '" + printable(o.name) + "'";
  if (state.dim != 3 && state.dim != 4)
    fail(sd.cull->where,
         "\"cull\": \"back\" culls the facets of a 3-D or 4-D object, and the "
         "scene has dim " +
             std::to_string(state.dim) + "; expected dim 3 or 4, or no \"cull\"");
  const bool has_facets = state.dim == 3 ? !o.mesh.faces.empty() : !o.mesh.cells.empty();
  if (!has_facets || o.gaussian)
    fail(sd.cull->where, what + " has no " + (state.dim == 3 ? "faces" : "cells") +
                             " to cull; expected a polytope, an OFF file that lists its " +
                             (state.dim == 3 ? "faces" : "cells (4OFF)") + ", or no \"cull\"");
}

void build_faces_and_cells(BuildState& state, const ObjectDescription& od, SceneObject& o) {
  const bool cells = draws_cells(od.style);
  const bool cull = o.style.cull == Culling::kBack;
  if (!cells && o.style.face_opacity <= 0 && !cull) return;
  const SourceLocation where = cells                      ? cell_key_where(*od.style)
                               : o.style.face_opacity > 0 ? od.style->face_opacity->where
                                                          : od.style->cull->where;
  try {
    ensure_faces(o, cells || (cull && state.dim == 4), state.description.file, state.total_faces);
  } catch (const InputError& e) {
    throw e.relocated(where);
  }
  if (cells)
    shrunk_cells(state, od, where, o);
  else if (o.style.face_opacity > 0)
    plain_faces(state, where, o);
  if (cull) check_culled_facets(state, *od.style, o);
}

}  // namespace

bool draws_cells(const std::optional<StyleDescription>& sd) {
  return sd && (sd->cell_colors || sd->cell_shrink || sd->cells);
}

void faces_and_cells(BuildState& state, const ObjectDescription& od, SceneObject& o) {
  build_faces_and_cells(state, od, o);
  if (o.style.face_shading != FaceShading::kNone && !o.draws_faces())
    state.warnings.push_back(od.style->face_shading->where.to_string() + ": object '" +
                             printable(o.name) +
                             "' draws no faces, so face_shading lights nothing; expected "
                             "face_opacity > 0 or a cell key");
}

void hidden_line_warnings(BuildState& state, const Scene& scene) {
  const bool faces = std::any_of(scene.objects.begin(), scene.objects.end(),
                                 [](const SceneObject& o) { return o.draws_faces(); });
  if (faces) return;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].style.hidden == HiddenLines::kShow) continue;
    state.warnings.push_back(state.description.objects[i].style->hidden->where.to_string() +
                             ": no object draws faces, so \"hidden\" hides nothing; expected an "
                             "object with face_opacity > 0 in front of the edges");
  }
}

}  // namespace ndr
