#pragma once
// VideoPixels: a frame as the raw pixels that ffmpeg reads (video_format.h), from a framebuffer
// while rendering, or from a frame file on disk (to make a video of frames rendered earlier or on
// a farm).
//
//   rgb24 (mp4, webm, gif): each pixel composited over the opaque background colour in linear
//       light, C + B·(1 − α) (framebuffer.h's "over"), then sRGB-encoded to 8 bits by the same
//       quantiser as 8-bit PNG frames, so an opaque frame's bytes equal its PNG's.
//   rgba64le (mov): 16-bit sRGB colour with straight alpha (colour divided by α where α < 1),
//       little-endian, as in a 16-bit RGBA PNG.

#include <ndrender/encode/video_format.h>
#include <ndrender/raster/framebuffer.h>
#include <ndrender/scene/scene.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace ndr {

// Fills `out` (resized to width × height × raw_bytes_per_pixel(format)).
void video_pixels(const Framebuffer& framebuffer, VideoFormat format, const LinearRgb& background,
                  std::vector<std::uint8_t>& out);

// A frame file (PNG of 8 or 16 bits, RGB or RGBA; or EXR) read back into a framebuffer:
// linear, premultiplied. Throws InputError naming the file if it cannot be read or is not
// width × height.
Framebuffer read_frame_file(const std::filesystem::path& file, int width, int height);

}  // namespace ndr
