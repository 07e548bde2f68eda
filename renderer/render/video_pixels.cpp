#include "render/video_pixels.h"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>

#include "core/error.h"
#include "core/srgb.h"
#include "render/oiio_message.h"
#include "render/png_structure.h"

namespace ndr {

namespace fs = std::filesystem;

void video_pixels(const Framebuffer& fb, VideoFormat format, const LinearRgb& background,
                  std::vector<std::uint8_t>& out) {
  const SrgbQuantizer& q = SrgbQuantizer::instance();
  const std::size_t pixels = std::size_t(fb.width()) * std::size_t(fb.height());
  out.resize(pixels * std::size_t(raw_bytes_per_pixel(format)));
  std::uint8_t* o = out.data();
  if (raw_pixel_format(format) == "rgb24") {
    const float bg[3] = {background.r, background.g, background.b};
    for (int y = 0; y < fb.height(); ++y) {
      const float* p = fb.row(y);
      for (int x = 0; x < fb.width(); ++x, p += 4, o += 3) {
        const float keep = 1.0f - std::clamp(p[3], 0.0f, 1.0f);
        for (int c = 0; c < 3; ++c) o[c] = q.to_uint8(p[c] + bg[c] * keep);
      }
    }
    return;
  }
  // rgba64le: straight alpha, as write_frame's 16-bit RGBA PNG.
  auto put16 = [](std::uint8_t*& dst, std::uint16_t v) {
    *dst++ = static_cast<std::uint8_t>(v & 0xff);
    *dst++ = static_cast<std::uint8_t>(v >> 8);
  };
  for (int y = 0; y < fb.height(); ++y) {
    const float* p = fb.row(y);
    for (int x = 0; x < fb.width(); ++x, p += 4) {
      const float a = std::clamp(p[3], 0.0f, 1.0f);
      const float inv = a > 0.0f && a < 1.0f ? 1.0f / a : (a > 0.0f ? 1.0f : 0.0f);
      for (int c = 0; c < 3; ++c) put16(o, q.to_uint16(p[c] * inv));
      put16(o, static_cast<std::uint16_t>(a * 65535.0f + 0.5f));
    }
  }
}

Framebuffer read_frame_file(const fs::path& file, int width, int height) {
  if (const auto problem = png_structure_problem(file)) {
    throw InputError(SourceLocation{file.string()}, "cannot read this frame: " + *problem);
  }
  OIIO::ImageBuf in(file.string());
  // Read as float: PNG values become encoded/maxval exactly; EXR stays linear.
  if (!in.read(0, 0, true, OIIO::TypeDesc::FLOAT) || in.spec().nchannels < 3) {
    throw InputError(SourceLocation{file.string()},
                     "cannot read this frame: " + oiio_message(in.geterror()));
  }
  const OIIO::ImageSpec& spec = in.spec();
  if (spec.width != width || spec.height != height) {
    throw InputError(SourceLocation{file.string()},
                     "the frame is " + std::to_string(spec.width) + "×" +
                         std::to_string(spec.height) + " pixels; expected " +
                         std::to_string(width) + "×" + std::to_string(height));
  }
  const bool encoded = spec.format != OIIO::TypeDesc::FLOAT && spec.format != OIIO::TypeDesc::HALF;
  const int channels = spec.nchannels;
  const bool alpha = channels >= 4;
  Framebuffer fb(width, height);
  std::vector<float> row(std::size_t(width) * std::size_t(channels));
  for (int y = 0; y < height; ++y) {
    in.get_pixels(OIIO::ROI(0, width, y, y + 1, 0, 1, 0, channels), OIIO::TypeDesc::FLOAT,
                  row.data());
    float* out = fb.row(y);
    for (int x = 0; x < width; ++x, out += 4) {
      const float* p = row.data() + std::size_t(x) * channels;
      const float a = alpha ? std::clamp(p[3], 0.0f, 1.0f) : 1.0f;
      for (int c = 0; c < 3; ++c) {
        // PNG: sRGB-encoded straight colour → linear, premultiplied. EXR: already both.
        out[c] = encoded ? srgb_decode(p[c]) * a : p[c];
      }
      out[3] = a;
    }
  }
  return fb;
}

}  // namespace ndr
