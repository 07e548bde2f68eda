#pragma once
// FloatImage: a picture read from a file (or drawn for a plot), as float samples, with what its
// file said about them. The type that crosses the image I/O module's boundary (image_io.h) in
// place of OpenImageIO's ImageBuf, so that code outside the module never includes OIIO.

#include <cstddef>
#include <string>
#include <vector>

namespace ndr {

struct FloatImage {
  int width = 0, height = 0, channels = 0;
  int depth = 1;  // > 1: a volume image (OpenImageIO reads some); ndrender uses 2-D images only
  std::vector<std::string> channel_names;  // "R", "G", "B", "A", "Z", …
  int alpha_channel = -1;                  // −1: none
  int z_channel = -1;                      // −1: none
  // Integer samples in the file (PNG, 8- or 16-bit TIFF, …): the values are the codes over their
  // maximum, in [0, 1] (sRGB-encoded for our frames). False for float or half samples (EXR).
  bool encoded = true;
  int bits = 8;               // bits per sample in the file
  std::string format_name;    // OpenImageIO's name of the file format: "png", "openexr", …
  std::vector<float> pixels;  // width × height × channels, rows top to bottom (empty: header only)

  float at(int x, int y, int c) const {
    return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) +
                  std::size_t(c)];
  }
};

}  // namespace ndr
