#pragma once
// Scenes for Python: ndrender.Scene (load, from_dict, render to numpy, render_to a folder,
// export_gltf) on the library's pipeline (scene/scene_loader.h, render/frame_renderer.h,
// render/render_animation.h, export/gltf_exporter.h); see scene_bindings.cpp.

#include <pybind11/pybind11.h>

namespace ndr::python {

void bind_scenes(pybind11::module_& m);

}  // namespace ndr::python
