#pragma once
// SceneParser: scene text (JSON with comments) → SceneDescription, through the JSON reader
// (core/json_reader.h). This stage checks the syntax and the structure — every key known (a key
// the parser did not read is an error, with the nearest known key suggested), every value of the
// right JSON type, no key given twice — and records where each value is. It does not apply
// defaults, check ranges or read referenced files: build_scene() does.

#include <ndrender/scene/scene_description.h>

#include <filesystem>
#include <map>
#include <string>

namespace ndr {

// `file` names the text in messages; `directory` is where its relative file names point.
SceneDescription parse_scene(const std::string& text, const std::string& file,
                             const std::string& directory = ".");
// Reads the file (InputError if it is missing) and parses it.
SceneDescription parse_scene_file(const std::filesystem::path& path);

// The keys the parser reads in each section of `text` ("scene", "style", "shape off", …), as the
// JSON reader recorded them: what the schema and README tests compare against.
std::map<std::string, std::vector<std::string>> scene_keys_read(const std::string& text);

}  // namespace ndr
