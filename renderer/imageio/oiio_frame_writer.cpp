#include <OpenImageIO/imageio.h>
#include <ndrender/core/error.h>
#include <ndrender/imageio/atomic_image_output.h>
#include <ndrender/imageio/oiio_frame_writer.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace ndr {

namespace fs = std::filesystem;

namespace {

void write_png(const Framebuffer& fb, AtomicImageOutput& file, const FrameFileOptions& options) {
  const bool sixteen = options.bits == 16;
  const int channels = options.alpha ? 4 : 3;
  OIIO::ImageSpec spec(fb.width(), fb.height(), channels,
                       sixteen ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
  spec.attribute("png:compressionLevel", 1);
  spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
  spec.attribute("oiio:ColorSpace", "sRGB");
  if (options.alpha) spec.attribute("oiio:UnassociatedAlpha", 1);  // we hand over straight alpha
  if (options.format == ImageFormat::kTiff) spec.attribute("compression", "zip");
  if (options.dpi > 0) {
    // Floats: OIIO 2.4's PNG writer misreads an integer XResolution (300 became 100 dpi).
    spec.attribute("XResolution", static_cast<float>(options.dpi));
    spec.attribute("YResolution", static_cast<float>(options.dpi));
    spec.attribute("ResolutionUnit", "inch");
  }
  file.open(spec);
  OIIO::ImageOutput& out = file.output();
  std::vector<std::uint8_t> row8;
  std::vector<std::uint16_t> row16;
  for (int y = 0; y < fb.height(); ++y) {
    bool ok;
    if (sixteen) {
      row16.resize(std::size_t(fb.width()) * channels);
      quantise_srgb16_row(fb.row(y), fb.width(), options.alpha, row16.data());
      ok = out.write_scanline(y, 0, OIIO::TypeDesc::UINT16, row16.data());
    } else {
      row8.resize(std::size_t(fb.width()) * channels);
      quantise_srgb8_row(fb.row(y), fb.width(), options.alpha, row8.data());
      ok = out.write_scanline(y, 0, OIIO::TypeDesc::UINT8, row8.data());
    }
    if (!ok) file.fail("write failed");
  }
}

void write_exr(const Framebuffer& fb, AtomicImageOutput& file) {
  OIIO::ImageSpec spec(fb.width(), fb.height(), 5, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A", "Z"};
  spec.alpha_channel = 3;
  spec.z_channel = 4;
  spec.attribute("compression", "zip");
  spec.attribute("DateTime",
                 "2000:01:01 00:00:00");  // reproducible bytes (the writer stamps "now" otherwise)
  file.open(spec);
  std::vector<float> row(std::size_t(fb.width()) * 5);
  for (int y = 0; y < fb.height(); ++y) {
    const float* px = fb.row(y);
    const float* z = fb.has_depth() ? fb.depth_row(y) : nullptr;
    for (int x = 0; x < fb.width(); ++x) {
      std::copy(px + 4 * x, px + 4 * x + 4, row.data() + 5 * x);
      row[5 * x + 4] = z ? z[x] : std::numeric_limits<float>::infinity();
    }
    if (!file.output().write_scanline(y, 0, OIIO::TypeDesc::FLOAT, row.data()))
      file.fail("write failed");
  }
}

}  // namespace

void oiio_write_frame(const Framebuffer& framebuffer, const fs::path& target,
                      const FrameFileOptions& options) {
  AtomicImageOutput file(target);
  if (options.format == ImageFormat::kExr) {
    write_exr(framebuffer, file);
  } else {
    write_png(framebuffer, file, options);  // PNG or TIFF
  }
  file.commit();
}

}  // namespace ndr
