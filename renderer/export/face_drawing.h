#pragma once
// FaceDrawing: what the exports (glTF --faces, POV-Ray) draw of an object's 2-faces, as triangles
// over corner points in the object's n-D frame, with a base colour per point.
//
// The scene has already decided what is drawn (scene_builder, scenes/README.md "Faces and
// cells"): faces are drawn when style.face_opacity > 0, each in style.face_color or its entry of
// SceneObject::face_colors; cells have been replaced by their shrunk copies (geometry/
// shrunk_cells.h), so their faces are plain faces of the object's mesh with the cell's colour.
//  - Without per-face colours the points are the mesh's vertices (shared by adjacent faces).
//  - With them, each (vertex, colour) pair is one point, so that a vertex where faces of two
//    colours meet has a copy in each, and a colour never bleeds across a face.
// Each polygon is triangulated once in n-D (polygon_triangulation.h); the opacity of every
// triangle is face_opacity (the depth cue and the object's opacity apply on top, as for edges).
//
// The points are in the object's frame, so that they go through view_from_object and the chain as
// the mesh's vertices do (View3d::points).

#include <ndrender/export/polygon_triangulation.h>
#include <ndrender/scene/scene.h>

#include <Eigen/Dense>
#include <vector>

namespace ndr {

struct FaceDrawing {
  Eigen::MatrixXd points;           // n×P corner points in the object's frame
  std::vector<LinearRgb> colors;    // P: the base colour of each point (before the depth cue)
  std::vector<Triangle> triangles;  // indices into the points
  std::size_t polygons = 0;         // faces drawn
  float opacity = 0;                // face_opacity

  bool empty() const { return triangles.empty(); }
};

// Whether the style draws the object's faces at all (cheap: no triangulation).
bool draws_faces(const SceneObject& object);

// Points the drawing will have at most, without building it (for size checks): V, or the faces'
// corners with per-face colours.
std::size_t face_drawing_points(const SceneObject& object);

FaceDrawing face_drawing(const SceneObject& object);

}  // namespace ndr
