#pragma once
// OffExport: one object's geometry as drawn at one frame, posed in the world and sliced, as n-D
// OFF (geometry/off_reader.h: format_off), for Stella4D, Miratope or a test (`ndrender export
// off`).
//
// The vertices are world coordinates, w = R(t)·p + T(t) (the object's pose, after a Gaussian's
// template map), so the camera is not in them. A sliced object writes its section by the
// hyperplane at t (projection/drawn_mesh.h): a polytope's section vertices (on the hyperplane, in
// n-D), edges and faces; a Gaussian's section ellipsoid as its wire frame; a point set the points
// within the slab. An object without a slice writes its mesh, with its faces and cells (built for
// a generated polytope if they are not). The file lists faces when there are any (its edges are
// then their sides, as an OFF reader derives them), else its edges as "2 a b" lines.

#include <ndrender/geometry/wire_mesh.h>
#include <ndrender/scene/scene.h>

#include <filesystem>

namespace ndr {

// The geometry of object `object` at frame `frame` in world coordinates, as written.
WireMesh posed_geometry(const Scene& scene, int object, int frame);

// Writes it to `file` (atomically). Throws OutputError when the file cannot be written.
void export_off(const Scene& scene, int object, int frame, const std::filesystem::path& file);

}  // namespace ndr
