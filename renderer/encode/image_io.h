#pragma once
// image_io(): the image I/O module, loaded with dlopen on first use. Everything that needs
// OpenImageIO (EXR and TIFF frames, reading images of any format, the GIF preview) lives in
// libndrender_imageio.so (renderer/imageio/), a shared library this project builds; the ndrender
// executable and the Python module do not link OpenImageIO, so commands that never touch such a
// file (--version, check, interp, render of PNG frames, …) start without loading its 263 libraries
// (README, Performance).
//
// Where the module is looked for, relative to the file that holds this code (the executable, or
// the Python module's _core.so), never through LD_LIBRARY_PATH or the working folder:
//   1. the same folder (the build tree: build/renderer/ beside ndrender, build/python/ndrender/
//      beside _core.so; an installed Python package: beside _core.so);
//   2. ../lib/ndrender/ from that folder (an executable installed in PREFIX/bin).
// A process that already has the module loaded (a test program linked with it) uses that copy.
// When it is missing or cannot be loaded, every call throws one OutputError line (exit code 3) that
// names the places looked at.

#include <ndrender/encode/float_image.h>
#include <ndrender/encode/frame_report.h>
#include <ndrender/encode/image_io_api.h>

#include <filesystem>
#include <vector>

namespace ndr {

class ImageIo {
 public:
  explicit ImageIo(const ImageIoApi* api) : api_(api) {}
  void write_frame(const Framebuffer& framebuffer, const std::filesystem::path& target,
                   const FrameFileOptions& options) const;
  // Throws InputError naming the file when OpenImageIO cannot read it.
  FloatImage read_image(const std::filesystem::path& path) const;
  FloatImage read_header(const std::filesystem::path& path) const;
  FrameReport check_frame(const std::filesystem::path& path, int width, int height,
                          bool full_decode) const;
  void write_gif_preview(const std::vector<std::filesystem::path>& frames,
                         const std::filesystem::path& target, double fps, int max_size) const;

 private:
  const ImageIoApi* api_;
};

// Loads the module on the first call (thread-safe); throws OutputError (exit code 3) if it
// cannot, and tries again on the next call.
const ImageIo& image_io();

// The module's file name, and the places image_io() looks for it, in order.
inline constexpr const char* kImageIoModuleName = "libndrender_imageio.so";
std::vector<std::filesystem::path> image_io_module_candidates();

// Throws the error an ImageIoFailure describes (nothing for kNone).
void rethrow(const ImageIoFailure& failure);

}  // namespace ndr
