#pragma once
// StillFile: when `render -o NAME` names one image file instead of a folder of frames.
//
// The rule (README, "Videos, GIFs and stills"): -o is a file when exactly one frame is asked for
// (--frame N, or --frames N) and NAME ends in a still extension; otherwise it is a folder of
// frame_NNNN files. still_formats() is the one list of those extensions: a new still format
// (a vector format, say) is added there and nowhere else.

#include <ndrender/encode/image_writer.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct StillFormat {
  std::string extension;  // lower case, with the dot: ".png"
  ImageFormat format;
};

// .png, .exr, .tif, .tiff, and the vector formats .svg and .pdf (vector/vector_frame_writer.h).
const std::vector<StillFormat>& still_formats();

// The format for a name's extension (case-insensitive), or nullopt when it is not a still's.
std::optional<ImageFormat> still_format_for(const std::filesystem::path& name);

// The rule above: -o `output` for `frames_selected` frames is one still file.
bool is_still_output(const std::filesystem::path& output, std::size_t frames_selected);

// A name for one frame whose extension is an image format ndrender does not write (.jpg, .jpeg,
// .webp, .bmp, .gif, .avif, .heic, .jxl, .jp2, .tga, .ppm, .pgm, .pnm, .ico, .psd, .eps, …, any
// case) is a mistake, not a folder of that name (the rule above keeps "a folder" for extensions
// that are not an image format's): what to say, e.g. ".jpg is not a format ndrender writes;
// expected a still named .png, .exr, .tif, .tiff, .svg or .pdf, or -o DIR for a folder of
// frames"; nullopt for any other name.
std::optional<std::string> unsupported_still_problem(const std::filesystem::path& output);

// The resolution written into a still when --dpi is not given.
inline constexpr double kDefaultStillDpi = 300;

}  // namespace ndr
