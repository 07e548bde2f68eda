#include "render/image_writer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/error.h"
#include "core/srgb.h"
#include "render/atomic_image_output.h"

namespace ndr {

namespace fs = std::filesystem;

std::string extension_of(ImageFormat format) {
  switch (format) {
    case ImageFormat::kPng:
      return "png";
    case ImageFormat::kExr:
      return "exr";
    case ImageFormat::kTiff:
      return "tif";
    case ImageFormat::kSvg:
      return "svg";
    case ImageFormat::kPdf:
      return "pdf";
  }
  return "png";
}

ImageFormat parse_image_format(const std::string& name) {
  if (name == "png") return ImageFormat::kPng;
  if (name == "exr") return ImageFormat::kExr;
  if (name == "svg") return ImageFormat::kSvg;
  if (name == "pdf") return ImageFormat::kPdf;
  throw InputError("--format: '" + printable(name) +
                   "' is not an image format; expected png, exr, svg or pdf");
}

namespace {

// One row of a PNG: sRGB-encoded colour, straight alpha if asked.
template <class T>
void quantise_row(const float* px, int width, bool alpha, T* out) {
  const SrgbQuantizer& q = SrgbQuantizer::instance();
  const int channels = alpha ? 4 : 3;
  for (int x = 0; x < width; ++x, px += 4, out += channels) {
    float r = px[0], g = px[1], b = px[2];
    if (alpha) {
      const float a = std::clamp(px[3], 0.0f, 1.0f);
      // PNG stores straight colour: divide the premultiplied colour by alpha where it is partial.
      // Where alpha is 0 there is no colour to recover; 0 is what readers expect.
      if (a < 1.0f) {
        const float inv = a > 0.0f ? 1.0f / a : 0.0f;
        r *= inv;
        g *= inv;
        b *= inv;
      }
      if constexpr (sizeof(T) == 1) {
        out[3] = static_cast<T>(a * 255.0f + 0.5f);
      } else {
        out[3] = static_cast<T>(a * 65535.0f + 0.5f);
      }
    }
    if constexpr (sizeof(T) == 1) {
      out[0] = q.to_uint8(r);
      out[1] = q.to_uint8(g);
      out[2] = q.to_uint8(b);
    } else {
      out[0] = q.to_uint16(r);
      out[1] = q.to_uint16(g);
      out[2] = q.to_uint16(b);
    }
  }
}

}  // namespace

void quantise_srgb8_row(const float* row, int width, bool alpha, std::uint8_t* out) {
  quantise_row(row, width, alpha, out);
}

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
      quantise_row(fb.row(y), fb.width(), options.alpha, row16.data());
      ok = out.write_scanline(y, 0, OIIO::TypeDesc::UINT16, row16.data());
    } else {
      row8.resize(std::size_t(fb.width()) * channels);
      quantise_row(fb.row(y), fb.width(), options.alpha, row8.data());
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

void write_frame(const Framebuffer& framebuffer, const fs::path& target,
                 const FrameFileOptions& options) {
  if (options.format != ImageFormat::kExr && options.bits != 8 && options.bits != 16) {
    throw InputError("--bits: PNG frames have 8 or 16 bits per channel, not " +
                     std::to_string(options.bits));
  }
  NDR_DCHECK(options.format == ImageFormat::kPng || options.format == ImageFormat::kExr);
  AtomicImageOutput file(target);
  if (options.format == ImageFormat::kExr) {
    write_exr(framebuffer, file);
  } else {
    write_png(framebuffer, file, options);
  }
  file.commit();
}

}  // namespace ndr
