#pragma once
// compare_scene_with_references: the golden-image check of a scene — render exactly the frames a
// reference folder holds, in the references' format and bit depth, and compare each with its
// reference (frame_comparison.h, image_compare.h: one rule and one set of tolerances).
// `ndrender compare REF SCENE` and the project's golden tests (tests/golden) both call it.

#include <ndrender/compare/frame_comparison.h>
#include <ndrender/encode/image_writer.h>
#include <ndrender/scene/scene.h>

#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

namespace ndr {

// The format and bit depth of the reference frames; throws InputError if the folder holds none,
// a file cannot be read, or they mix formats or depths.
std::pair<ImageFormat, int> reference_format(const std::vector<std::filesystem::path>& references);

// Renders the reference folder's frames of `scene` into `render_dir` (which must exist) and
// compares them. Throws InputError if the folder holds no frames, or one beyond the animation.
std::vector<FrameComparison> compare_scene_with_references(
    const Scene& scene, const std::filesystem::path& reference_dir,
    const std::filesystem::path& render_dir, const CompareTolerance& tolerance = {},
    const std::optional<std::filesystem::path>& diff_dir = std::nullopt, int threads = 0);

}  // namespace ndr
