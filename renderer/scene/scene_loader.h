#pragma once
// load_scene: read a scene file (JSON with comments, format in scenes/README.md), check it, and
// build the Scene. The two stages stay separate types: parse → SceneDescription (with source
// locations), build → Scene (validated, ready to render).
//
// Throws InputError with file:line:col (or the JSON path) and what was expected for any problem:
// a missing file, a syntax error, an unknown key, a wrong type, a value out of range, a matrix
// that is not a rotation, a referenced file that is missing, a size too large to render.

#include <ndrender/scene/scene.h>

#include <filesystem>

namespace ndr {

// `threads`: as build_scene's (scene_builder.h); ≤ 0: every core.
Scene load_scene(const std::filesystem::path& path, int threads = 0);

}  // namespace ndr
