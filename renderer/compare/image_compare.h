#pragma once
// Image comparison for golden-image tests: the project's own (tests/golden) and the users'
// (`ndrender compare`), one code path and one set of default tolerances for both.
//
// Two images match when they have the same width, height and channels, and no more than
// fail_percent % of their pixels "fail". A pixel fails when any channel differs by more than
// `fail` (on values in [0, 1] as read; for EXR frames the colour channels). The rule and the
// statistics are those of OpenImageIO's ImageBufAlgo::compare, which this replaced when OIIO moved
// into the image I/O module (encode/image_io.h): the mean error is over every compared sample. An
// EXR depth channel (Z) fails a pixel when one side is empty (+∞) and the other not, or the depths
// differ by more than `fail` relative to max(1, |Z|).
//
// Default tolerances, and why:
//   fail = 2/255: two steps of an 8-bit PNG. The renderer is deterministic, so frames from one
//     build match exactly; across compilers and CPUs, float contraction (FMA) and libm may move a
//     coverage value by one step at a stroke's edge.
//   fail_percent = 0.05 %: about 10 pixels of a 160×120 golden frame, room for those edge pixels
//     on a few strokes, while one missing or moved edge (tens to hundreds of pixels) still fails.

#include <ndrender/encode/float_image.h>

#include <cstdint>
#include <filesystem>
#include <string>

namespace ndr {

struct CompareTolerance {
  double fail = 2.0 / 255.0;
  double fail_percent = 0.05;
};

struct ImageDifference {
  bool comparable = true;  // false: sizes or channels differ (always a failure)
  std::string problem;     // why not comparable
  std::int64_t pixels = 0;
  std::int64_t failing_pixels = 0;
  double max_error = 0;
  int max_x = 0, max_y = 0, max_channel = 0;
  double mean_error = 0;
  bool passed = false;

  std::string summary() const;  // one line, e.g. "37 of 19200 pixels (0.19 %) differ by > 0.0078;
                                // max 0.52 at (80, 61) channel 1"
};

ImageDifference compare_images(const FloatImage& actual, const FloatImage& reference,
                               const CompareTolerance& tolerance = {});

// Reads a file as float through the image I/O module (a PNG is checked by png_structure.h
// first). Throws InputError naming the file if it cannot be read.
FloatImage read_image(const std::filesystem::path& path);

// |actual − reference| × kDiffGain on the colour channels, opaque, as an 8-bit PNG (atomically):
// the gain makes a one-step difference visible. Sizes may differ: the union is shown, the
// missing part as the other image's values. Written by encode/png_writer.h.
constexpr float kDiffGain = 8.0f;
void write_difference_image(const FloatImage& actual, const FloatImage& reference,
                            const std::filesystem::path& target);

}  // namespace ndr
