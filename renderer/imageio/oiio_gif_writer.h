#pragma once
// encode/gif_preview.h's animated GIF, assembled in the image I/O module: frames read, scaled and
// written through OpenImageIO (its GIF writer).

#include <filesystem>
#include <vector>

namespace ndr {

void oiio_write_gif_preview(const std::vector<std::filesystem::path>& frames,
                            const std::filesystem::path& target, double fps, int max_size);

}  // namespace ndr
