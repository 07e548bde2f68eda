#pragma once
// SampleSet: the samples of one distribution for the Gaussian experiment (paper §4.2), one sample
// a row, read from either
//  - a folder of images: every image file in it (sorted by name), converted to greyscale
//    (Rec. 709 luma for colour, values in [0, 1]) and flattened row by row; all images of a folder
//    must have one size; or
//  - a CSV file: one sample a line, numbers separated by commas; blank lines and lines starting
//    with '#' are skipped; every line has the same number of values.
//
// Both are bounded before they are read: the CSV file is a regular file of at most
// kMaxSampleFileBytes (core/input_file.h), each image a regular file of at most
// kMaxImageFileBytes, and a set holds at most kMaxSampleValues values (checked from the CSV as it
// is read, and from the first image's header times the number of images).

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ndr {

inline constexpr std::size_t kMaxSampleValues = std::size_t{1} << 27;  // 1 GiB of doubles a set
inline constexpr std::uintmax_t kMaxImageFileBytes = 256ull << 20;     // one image file

struct SampleSet {
  std::string source;       // the folder or file it was read from
  Eigen::MatrixXd samples;  // one sample per row
  int image_width = 0;      // the image size for a folder of images; 0 for CSV
  int image_height = 0;
};

// Reads a folder of images or a CSV file (by what `path` is). Throws InputError naming the file
// (and line:col for CSV) when something is unreadable, inconsistent or not a number.
SampleSet read_sample_set(const std::filesystem::path& path);

SampleSet read_csv_samples(const std::filesystem::path& file);
// The CSV text of `file` (which names it in errors).
SampleSet parse_csv_samples(std::string_view text, const std::filesystem::path& file);
SampleSet read_image_samples(const std::filesystem::path& folder);

}  // namespace ndr
