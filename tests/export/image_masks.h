#pragma once
// Test helpers for the POV-Ray checks: read a PNG into float linear-ish values, threshold it to a
// stroke mask, compare masks by intersection over union, and find a blob's centroid.
//
// Threshold (the "edge mask"): a pixel is ink when any of its channels differs from the
// background's by more than `threshold` (0..1 of full scale), compared in LINEAR light
// (to_linear()): both renderers compute coverage × colour in linear light and only then encode
// sRGB, so in linear light a threshold cuts every stroke's anti-aliased border at the same
// coverage whichever renderer drew it (encoded values would stretch dark borders and squash
// light ones, differently for each renderer's filter).

#include <Eigen/Dense>
#include <filesystem>
#include <string>
#include <vector>

namespace ndr::test {

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // values 0..1 as stored (sRGB-encoded for PNG), row-major
  float at(int x, int y, int c) const {
    return pixels[(std::size_t(y) * width + x) * channels + c];
  }
};

Image read_image(const std::filesystem::path& path);  // throws std::runtime_error
Image to_linear(const Image& srgb);                   // the sRGB transfer function undone

struct Mask {
  int width = 0, height = 0;
  std::vector<unsigned char> on;
  std::size_t count() const;
};

// Ink where some channel differs from `background` (encoded, 0..1) by more than `threshold`.
Mask ink_mask(const Image& image, const Eigen::Vector3f& background, float threshold);
// Ink at half maximum: where some channel differs from `background` by more than half of the
// largest difference within `radius` pixels (and that largest difference exceeds `floor`). It cuts
// every stroke at half its own contrast, faint or strong, so it compares stroke widths (full width
// at half maximum) whatever the colours, and whatever space the image was blended in when each
// image is given in its own renderer's blending space.
Mask half_maximum_mask(const Image& image, const Eigen::Vector3f& background, int radius,
                       float floor);
// The background = the colour of the corner pixel (0, 0).
Eigen::Vector3f corner_colour(const Image& image);

double intersection_over_union(const Mask& a, const Mask& b);

void write_mask(const Mask& m, const std::filesystem::path& path);

// Centroid of |image − background| summed over channels (pixel centres at i + ½).
Eigen::Vector2d ink_centroid(const Image& image, const Eigen::Vector3f& background);

}  // namespace ndr::test
