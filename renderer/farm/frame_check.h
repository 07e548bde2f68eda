#pragma once
// FrameCheck: is a rendered frame on disk complete? A frame counts as done when its file exists,
// OpenImageIO can open it and decode every pixel, and its size is the scene's width × height.
// Used by `ndrender frames --check` (the farm's assembly step) to name every missing or broken
// frame before anything is assembled from them.

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

// What is wrong with the frame file at `path`, as a short phrase ("missing", "cannot be read: …",
// "is 64×48 pixels, expected 320×240"); nullopt when the frame is complete.
std::optional<std::string> frame_problem(const std::filesystem::path& path, int width, int height);

}  // namespace ndr
