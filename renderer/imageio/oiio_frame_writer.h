#pragma once
// Frame files written through OpenImageIO (atomic_image_output.h): EXR (float RGBA and Z) and
// TIFF, as encode/image_writer.h describes them; and PNG the way ndrender wrote it before its own
// writer (encode/png_writer.h): OIIO's libpng writer at zlib level 1, no row filter. That PNG
// path stays for the benchmark (tests/bench/bench_png.cpp), which measures the two in one run.

#include <ndrender/encode/image_writer.h>
#include <ndrender/raster/framebuffer.h>

#include <filesystem>

namespace ndr {

// Throws OutputError naming `target`; the target is then untouched.
void oiio_write_frame(const Framebuffer& framebuffer, const std::filesystem::path& target,
                      const FrameFileOptions& options);

}  // namespace ndr
