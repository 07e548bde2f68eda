#pragma once
// SampleSet: the samples of one distribution for the Gaussian experiment (paper §4.2), one sample
// a row, read from either
//  - a folder of images: every image file in it (sorted by name), converted to greyscale
//    (Rec. 709 luma for colour, values in [0, 1]) and flattened row by row; all images of a folder
//    must have one size; or
//  - a CSV file: one sample a line, numbers separated by commas; blank lines and lines starting
//    with '#' are skipped; every line has the same number of values.

#include <Eigen/Dense>
#include <filesystem>
#include <string>

namespace ndr {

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
SampleSet read_image_samples(const std::filesystem::path& folder);

}  // namespace ndr
