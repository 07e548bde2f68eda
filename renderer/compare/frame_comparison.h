#pragma once
// Frame-folder comparison: every reference frame (frame_<number>.png|exr in a folder) against the
// file of the same name in another folder, with image_compare.h's rule and tolerances. Used by
// the golden-image tests and by `ndrender compare`. Only the frames the reference folder holds
// are compared, so a user may keep a few key frames as references.

#include <ndrender/compare/image_compare.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ndr {

// frame_<digits>.<png|exr> files of `dir`, in frame order. Throws InputError if `dir` is not a
// readable folder.
std::vector<std::filesystem::path> list_frame_files(const std::filesystem::path& dir);

// The frame number in a frame file's name ("frame_0042.png" → 42), or nullopt for other names.
std::optional<int> frame_number_of(const std::filesystem::path& file);

struct FrameComparison {
  std::filesystem::path reference;
  std::filesystem::path actual;
  bool missing = false;  // no such file among the actual frames
  ImageDifference difference;
  std::optional<std::filesystem::path> diff_image;  // written for a differing frame, if asked

  bool passed() const { return !missing && difference.passed; }
  std::string line() const;  // "frame_0003.png: 37 of 19200 pixels … " or "…: missing in DIR"
};

// Compares each (reference, actual) pair; a missing actual file is a failure.
// diff_dir: where to write "<frame name>.diff.png" for each frame that differs (created if
// needed); nullopt writes none.
std::vector<FrameComparison> compare_frames(
    const std::vector<std::pair<std::filesystem::path, std::filesystem::path>>&
        reference_and_actual,
    const CompareTolerance& tolerance = {},
    const std::optional<std::filesystem::path>& diff_dir = std::nullopt);

// Every reference frame of reference_dir against the file of the same name in actual_dir.
std::vector<FrameComparison> compare_frame_folders(
    const std::filesystem::path& reference_dir, const std::filesystem::path& actual_dir,
    const CompareTolerance& tolerance = {},
    const std::optional<std::filesystem::path>& diff_dir = std::nullopt);

}  // namespace ndr
