#pragma once
// The image I/O module's interface (image_io.h loads the module; renderer/imageio/ implements
// it): one C entry point, ndrender_image_io_api(), returning a table of functions. Each function
// reports a failure in an ImageIoFailure rather than by throwing, so no exception crosses the
// shared library's boundary; image_io.h turns it back into the same InputError or OutputError.
// The table's version and size are checked on load: a module from another build is refused.

#include <ndrender/core/error.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ndr {

class Framebuffer;
struct FrameFileOptions;
struct FrameReport;
struct FloatImage;

// 2: FrameFileOptions::png_compression; 3: no render_line_plot (the plot is drawn with cairo);
// 4: ImageIoFailure::path.
inline constexpr int kImageIoApiVersion = 4;

struct ImageIoFailure {
  enum class Kind { kNone, kInput, kOutput, kOther };
  Kind kind = Kind::kNone;
  ExitCode code = ExitCode::kInternal;
  std::string what;      // the complete message (every kind)
  SourceLocation where;  // kInput: InputError's place
  std::string path;      // kOutput: OutputError's path ("" when the message names the place)
  std::string message;   // kInput, kOutput: the error's bare message
};

struct ImageIoApi {
  int version;
  std::size_t size;  // sizeof(ImageIoApi) in the module's build
  // encode/image_writer.h's write_frame for EXR and TIFF (and PNG through OpenImageIO, the
  // benchmark's baseline).
  void (*write_frame)(const Framebuffer&, const std::filesystem::path&, const FrameFileOptions&,
                      ImageIoFailure&);
  // The image as float; with header_only, everything but the pixels.
  void (*read_image)(const std::filesystem::path&, bool header_only, FloatImage&, ImageIoFailure&);
  // output/frame_files.h's check for a frame file OpenImageIO reads (EXR, TIFF).
  void (*check_frame)(const std::filesystem::path&, int width, int height, bool full_decode,
                      FrameReport&, ImageIoFailure&);
  // encode/gif_preview.h's write_gif_preview.
  void (*write_gif_preview)(const std::vector<std::filesystem::path>&, const std::filesystem::path&,
                            double fps, int max_size, ImageIoFailure&);
};

}  // namespace ndr

// The module's one exported symbol.
extern "C" const ndr::ImageIoApi* ndrender_image_io_api();
