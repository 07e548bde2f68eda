#pragma once
// The largest picture ndrender renders: at most kMaxImageSide pixels a side and kMaxImagePixels
// in all (8192 × 8192, a 1 GiB float RGBA framebuffer). The one rule, for the scene's image size,
// --width/--height and --pixel-scale, Python's resized() and every framebuffer.

#include <cstdint>
#include <string>

namespace ndr {

inline constexpr int kMaxImageSide = 16384;
inline constexpr double kMaxImagePixels = 8192.0 * 8192.0;

// render --pixel-scale K: 1/64 … 64. Below 1/64 a 1920×1080 frame is 30×17 pixels and a 1-pixel
// stroke 1/64 of one; nothing to see, and 1e-300 would be an empty 1×1 image.
inline constexpr double kMinPixelScale = 1.0 / 64;
inline constexpr double kMaxPixelScale = 64;
// render --dpi D, the resolution a PNG or TIFF records: 1 … 1 000 000 pixels per inch (a PNG's
// pHYs holds whole pixels per metre, so below 0.0254 dpi it would record 0).
inline constexpr double kMinDpi = 1;
inline constexpr double kMaxDpi = 1e6;

// Why a width × height picture cannot be rendered, or "" when it can:
// "16384×16384 = 268 435 456 pixels (a 4.0 GiB float RGBA framebuffer); the limit is 67 108 864
// pixels", or "0×10 pixels; width and height must be at least 1".
std::string image_size_problem(std::int64_t width, std::int64_t height);

// Throws InputError "<what> is <image_size_problem>" when there is one.
void check_image_size(std::int64_t width, std::int64_t height, const char* what = "the image");

}  // namespace ndr
