#pragma once
// SceneParser: scene text (JSON with comments) → SceneDescription. This stage checks the syntax
// and the structure — every key known (else the nearest known key is suggested), every value of
// the right JSON type, no key given twice — and records where each value is. It does not apply
// defaults, check ranges or read referenced files: build_scene() does.

#include <filesystem>
#include <string>

#include "scene/scene_description.h"

namespace ndr {

// `file` names the text in messages; `directory` is where its relative file names point.
SceneDescription parse_scene(const std::string& text, const std::string& file,
                             const std::string& directory = ".");
// Reads the file (InputError if it is missing) and parses it.
SceneDescription parse_scene_file(const std::filesystem::path& path);

}  // namespace ndr
