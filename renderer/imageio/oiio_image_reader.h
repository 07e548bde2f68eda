#pragma once
// Reading images through OpenImageIO, in the image I/O module: any format OIIO reads, as float
// (encode/float_image.h), and the frame check of output/frame_files.h for the formats the project
// does not check itself (EXR, TIFF).

#include <ndrender/encode/float_image.h>
#include <ndrender/encode/frame_report.h>

#include <filesystem>

namespace ndr {

// The image (subimage 0, every channel) as float, or with header_only everything but the pixels.
// Throws InputError naming the file when OpenImageIO cannot open or decode it.
FloatImage oiio_read_image(const std::filesystem::path& path, bool header_only);

// check_frame()'s part after the PNG check: opens the file, compares its size, and with
// full_decode decodes every scanline.
FrameReport oiio_check_frame(const std::filesystem::path& path, int width, int height,
                             bool full_decode);

}  // namespace ndr
