#pragma once
// The largest picture ndrender renders: at most kMaxImageSide pixels a side and kMaxImagePixels
// in all (8192 × 8192, a 1 GiB float RGBA framebuffer). The one rule, for the scene's image size,
// --width/--height and --pixel-scale, Python's resized() and every framebuffer.

#include <cstdint>
#include <string>

namespace ndr {

inline constexpr int kMaxImageSide = 16384;
inline constexpr double kMaxImagePixels = 8192.0 * 8192.0;

// Why a width × height picture cannot be rendered, or "" when it can:
// "16384×16384 = 268 435 456 pixels (a 4.0 GiB float RGBA framebuffer); the limit is 67 108 864
// pixels", or "0×10 pixels; width and height must be at least 1".
std::string image_size_problem(std::int64_t width, std::int64_t height);

// Throws InputError "<what> is <image_size_problem>" when there is one.
void check_image_size(std::int64_t width, std::int64_t height, const char* what = "the image");

}  // namespace ndr
