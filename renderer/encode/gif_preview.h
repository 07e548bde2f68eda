#pragma once
// write_gif_preview: an animated GIF assembled from frame files already on disk (PNG or EXR), so
// it works as well after a sharded render on a farm as after a single run.
//
// Each frame is read, turned to linear light (PNG: sRGB-decoded; EXR: already linear,
// premultiplied, i.e. over black), scaled down in linear light to fit a max_size × max_size box
// (never up), sRGB-encoded and appended. GIF itself allows 8-bit palettes only (OpenImageIO's
// writer dithers), whole-centisecond delays (100/fps, rounded down) and loops forever. Above
// kMaxGifFps (50; players slow delays under 2/100 s to 1/10 s) it keeps every k-th frame,
// k = gif_frame_step(fps) (encode/video_format.h, as --video .gif does), and plays at fps / k.

#include <filesystem>
#include <vector>

namespace ndr {

// The preview's path in a render folder: DIR/preview.gif.
std::filesystem::path gif_preview_path(const std::filesystem::path& dir);

// Returns the frame rate the GIF plays at (fps / k). Throws InputError if a frame cannot be read
// or sizes differ, OutputError if the GIF cannot be written. Written atomically.
double write_gif_preview(const std::vector<std::filesystem::path>& frames,
                         const std::filesystem::path& target, double fps, int max_size = 640);

}  // namespace ndr
