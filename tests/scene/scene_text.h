#pragma once
// Scenes written inline in a test: parsed as "test.json" with relative file names resolved in a
// folder of the source tree, built, and (error_of) the InputError's message, for the scene tests.

#include <ndrender/core/error.h>
#include <ndrender/scene/scene_builder.h>
#include <ndrender/scene/scene_parser.h>

#include <filesystem>
#include <string>

namespace ndr::test {

// `folder`: relative to the source tree, e.g. "scenes" or "tests/data/off".
inline Scene build_scene_text(const std::string& text, const std::string& folder = "scenes") {
  return build_scene(parse_scene(text, "test.json",
                                 (std::filesystem::path(NDRENDER_SOURCE_DIR) / folder).string()));
}

// The message of the InputError that building the scene throws, or "(no error)".
inline std::string scene_error(const std::string& text, const std::string& folder = "scenes") {
  try {
    build_scene_text(text, folder);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace ndr::test
