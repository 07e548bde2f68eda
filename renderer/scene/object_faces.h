#pragma once
// ensure_faces: the one way to have a scene object's faces (and cells) built when the scene did
// not build them. The scene builder builds them only for objects that draw them (face_opacity > 0,
// or the cell keys; scenes/README.md); an exporter that writes faces or cells for every object
// calls ensure_faces() first.
//
// Faces come from three places: a generated polytope (SceneObject::faced_shape, built here by
// geometry/polytope_faces.h), an OFF file's face and cell lines, and a mesh shape's "faces" (both
// read with the file or the scene, so ensure_faces() has nothing to build for them). Points and
// Gaussians have none.

#include <ndrender/scene/scene.h>

#include <string>

namespace ndr {

// Builds o.mesh.faces, and with `cells` also o.mesh.cells, when o is a generated polytope whose
// faces (or cells) are not built yet; does nothing otherwise. `faces_so_far`: the polygons of
// the objects already holding faces (scene/scene_limits.h). Throws InputError naming `scene_file`
// and the object when they would exceed kMaxFaces or the memory limit, before building anything.
void ensure_faces(SceneObject& o, bool cells, const std::string& scene_file,
                  double faces_so_far = 0);

// ensure_faces() for every object of the scene, counting the faces as it goes.
void ensure_faces(Scene& scene, bool cells);

}  // namespace ndr
