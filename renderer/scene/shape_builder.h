#pragma once
// ShapeBuilder: an object's "shape" → its mesh in the object's own frame: the generated n-D
// polytopes and 4-D polytopes, an OFF file, a point file (with its colours and sizes from data,
// point_data_style.h), an explicit mesh, or a Gaussian's unit ellipsoid template. Each shape's
// size is checked against the limits before it is generated or once its file is read
// (scene_size_check.h); files are found relative to the scene file's folder.

#include <ndrender/geometry/off_reader.h>
#include <ndrender/scene/build_state.h>
#include <ndrender/scene/scene.h>

namespace ndr {

// The mesh of `shape`. A point file's colours and sizes from data go to `object`; an OFF file's
// colours per element to `off_colors` (its mesh left empty).
WireMesh object_mesh(const BuildState& state, const ShapeDescription& shape, SceneObject& object,
                     OffPolytope& off_colors);
// The generated polytope a shape type is (kNone for files, meshes, points and Gaussians).
FacedShape faced_shape(ShapeType type);

}  // namespace ndr
