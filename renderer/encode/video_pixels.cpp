#include <ndrender/core/error.h>
#include <ndrender/core/srgb.h>
#include <ndrender/encode/image_io.h>
#include <ndrender/encode/png_structure.h>
#include <ndrender/encode/video_pixels.h>

#include <algorithm>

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
    throw InputError(SourceLocation{file.string(), 0, 0, {}},
                     "cannot read this frame: " + *problem);
  }
  // Read as float: PNG values become encoded/maxval exactly; EXR stays linear.
  const FloatImage in = image_io().read_image(file);
  if (in.channels < 3) {
    throw InputError(SourceLocation{file.string(), 0, 0, {}},
                     "cannot read this frame: it has " + std::to_string(in.channels) +
                         " channels; expected RGB or RGBA");
  }
  if (in.width != width || in.height != height) {
    throw InputError(SourceLocation{file.string(), 0, 0, {}},
                     "the frame is " + std::to_string(in.width) + "×" + std::to_string(in.height) +
                         " pixels; expected " + std::to_string(width) + "×" +
                         std::to_string(height));
  }
  const bool encoded = in.encoded;
  const int channels = in.channels;
  const bool alpha = channels >= 4;
  Framebuffer fb(width, height);
  fb.mark_dirty(0, 0, width, height);  // every pixel is written below (framebuffer.h)
  for (int y = 0; y < height; ++y) {
    const float* row = in.pixels.data() + std::size_t(y) * std::size_t(width) * channels;
    float* out = fb.row(y);
    for (int x = 0; x < width; ++x, out += 4) {
      const float* p = row + std::size_t(x) * channels;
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
