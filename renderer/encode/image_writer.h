#pragma once
// Frame files, always written atomically (a temporary file beside the target, every write
// checked, renamed into place only when complete). output/frame_files.h names them and checks
// them.
//
//  PNG, 8 or 16 bit: sRGB-encoded (core/srgb.h), quantised here. RGB when the scene's background
//      is opaque (every pixel then is), else RGBA with straight alpha (colour un-premultiplied,
//      alpha linear). Written by the project's own encoder (encode/png_writer.h: Sub filter,
//      zlib's Z_RLE), which reads back through OpenImageIO with the same pixels and metadata as
//      OIIO's own PNG writer gave, at a fraction of the cost (tests/bench/bench_png.cpp).
//  TIFF (stills, output/still_file.h): as PNG (8 or 16 bit sRGB, RGB or straight RGBA), zip
//      compression, through OpenImageIO in the image I/O module (encode/image_io.h).
//  PNG and TIFF carry a resolution when FrameFileOptions::dpi is set (PNG's pHYs chunk holds
//      whole pixels per metre: 300 dpi is stored as 11811/m, read back as 299.9994 dpi).
//  EXR (through OpenImageIO, in the image I/O module): float R, G, B, A (linear, premultiplied, as
//  EXR expects) and Z, the depth of the nearest
//      stroke at each pixel (ProjectionChain's depth; +∞ where nothing was drawn). zip
//      compression (lossless), and a fixed DateTime so the bytes are reproducible.

#include <ndrender/raster/framebuffer.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ndr {

// kSvg and kPdf are vector frames, drawn by vector/vector_frame_writer.h (not write_frame).
enum class ImageFormat { kPng, kExr, kTiff, kSvg, kPdf };

// image_formats() is the one list of the formats and their file extensions, in the order messages
// name them; `frames`: a folder of frames can be written in it (render --format), not only a
// still (TIFF: output/still_file.h). The CLI's choices, help and messages, and the file names the
// render manifest (output/render_manifest.h) counts as frames, are all derived from it.
struct ImageFormatName {
  ImageFormat format;
  std::string_view extension;  // without the dot: "png"
  bool frames;
};
const std::vector<ImageFormatName>& image_formats();
// The extensions of the frame formats ("png", "exr", "svg", "pdf") and, for messages,
// "png, exr, svg or pdf" (with `upper_case`, "PNG, EXR, SVG or PDF").
std::vector<std::string> frame_format_names();
std::string frame_format_choices(bool upper_case = false);

// The extension without the dot ("tif" for TIFF), and back for the frame formats; parse throws
// InputError naming the choices.
std::string extension_of(ImageFormat format);
ImageFormat parse_image_format(const std::string& name);

// How PNG image data is compressed (encode/png_writer.h): kFast, the project's line-art encoder
// (encode/png_deflate.h), or kSmall (encode/png_small_encoder.h: with or without the adaptive row
// filters, whichever is smaller, through libdeflate), several times slower and smaller than
// Pillow's files on every frame of the benchmark (the README's "PNG frames").
enum class PngCompressionMode { kFast, kSmall };

struct FrameFileOptions {
  ImageFormat format = ImageFormat::kPng;
  int bits = 8;        // PNG: 8 or 16; EXR: always 32-bit float
  bool alpha = false;  // PNG: write an alpha channel (a background that is not opaque)
  double dpi = 0;      // PNG, TIFF: pixels per inch to record; 0 records none
  PngCompressionMode png_compression = PngCompressionMode::kFast;
};

// Throws OutputError naming `target` if any step of the write fails (a full disk included); the
// target is then untouched and no temporary is left. EXR needs a framebuffer with a depth plane.
// PNG or EXR only.
void write_frame(const Framebuffer& framebuffer, const std::filesystem::path& target,
                 const FrameFileOptions& options);

// The 8-bit PNG writer's quantisation of one framebuffer row, for callers that want the pixels
// rather than a file (the Python module): sRGB-encoded colour and, with `alpha`, a fourth channel
// of straight alpha; width × (alpha ? 4 : 3) bytes.
void quantise_srgb8_row(const float* row, int width, bool alpha, std::uint8_t* out);
// The same for 16 bits (the 16-bit PNG's samples, in native byte order).
void quantise_srgb16_row(const float* row, int width, bool alpha, std::uint16_t* out);

}  // namespace ndr
