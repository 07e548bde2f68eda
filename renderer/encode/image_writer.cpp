#include <ndrender/core/simd.h>
#include <ndrender/encode/image_writer.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#if NDRENDER_X86_SIMD
#include <emmintrin.h>
#endif

#include <ndrender/core/atomic_file.h>
#include <ndrender/core/error.h>
#include <ndrender/core/srgb.h>
#include <ndrender/encode/image_io.h>
#include <ndrender/encode/png_writer.h>

namespace ndr {

namespace fs = std::filesystem;

const std::vector<ImageFormatName>& image_formats() {
  static const std::vector<ImageFormatName> formats{{ImageFormat::kPng, "png", true},
                                                    {ImageFormat::kExr, "exr", true},
                                                    {ImageFormat::kTiff, "tif", false},
                                                    {ImageFormat::kSvg, "svg", true},
                                                    {ImageFormat::kPdf, "pdf", true}};
  return formats;
}

std::vector<std::string> frame_format_names() {
  std::vector<std::string> names;
  for (const ImageFormatName& f : image_formats()) {
    if (f.frames) names.emplace_back(f.extension);
  }
  return names;
}

std::string frame_format_choices(bool upper_case) {
  const std::vector<std::string> names = frame_format_names();
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    for (const char c : names[i])
      text += upper_case && c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c;
  }
  return text;
}

std::string extension_of(ImageFormat format) {
  for (const ImageFormatName& f : image_formats()) {
    if (f.format == format) return std::string(f.extension);
  }
  NDR_DCHECK(false);
  return "png";
}

ImageFormat parse_image_format(const std::string& name) {
  for (const ImageFormatName& f : image_formats()) {
    if (f.frames && f.extension == name) return f.format;
  }
  throw InputError("--format: '" + printable(name) + "' is not an image format; expected " +
                   frame_format_choices());
}

namespace {

// One row of a PNG: sRGB-encoded colour, straight alpha if asked. After each pixel, the run of
// pixels equal to it bit for bit (the flat background of line art, the inside of a wide stroke)
// is measured first, comparing 16 bytes (one pixel) at a time, and then takes the first pixel's
// samples by doubling copies: only the first pixel of a run goes through the quantiser's tables
// (tests/bench/bench_png.cpp measures this against one look-up per sample).
template <class T>
void quantise_pixel(const SrgbQuantizer& q, const float* px, bool alpha, T* out) {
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
    if (!alpha) {
      q.rgb_to_uint8(px, out);  // opaque frames: no division, the pixel as it is
      return;
    }
    out[0] = q.to_uint8(r);
    out[1] = q.to_uint8(g);
    out[2] = q.to_uint8(b);
  } else {
    out[0] = q.to_uint16(r);
    out[1] = q.to_uint16(g);
    out[2] = q.to_uint16(b);
  }
}

// The number of pixels from px on (at most n) whose 16 bytes equal those of `first`.
inline int equal_pixels(const float* first, const float* px, int n) {
  int k = 0;
#if NDRENDER_X86_SIMD
  const __m128i ref = _mm_loadu_si128(reinterpret_cast<const __m128i*>(first));
  for (const bool sse2 = simd_level() >= SimdLevel::kSse2; sse2 && k + 2 <= n; k += 2, px += 8) {
    const __m128i a = _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(px)), ref);
    const __m128i b =
        _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(px + 4)), ref);
    const int mask = _mm_movemask_epi8(a) | _mm_movemask_epi8(b) << 16;
    if (mask != -1) return k + ((mask & 0xffff) == 0xffff ? 1 : 0);
  }
#endif
  for (; k < n; ++k, px += 4) {
    if (std::memcmp(px, first, 16) != 0) break;
  }
  return k;
}

// out holds one pixel's `channels` samples; makes `count` pixels of them (count ≥ 1): sample by
// sample for a short run, else doubling what is copied each time.
template <class T>
void repeat_first_pixel(T* out, std::size_t channels, std::size_t count) {
  const std::size_t total = count * channels;
  if (count <= 8) {
    for (std::size_t i = channels; i < total; ++i) out[i] = out[i - channels];
    return;
  }
  for (std::size_t done = channels; done < total;) {
    const std::size_t n = std::min(done, total - done);
    std::memcpy(out + done, out, n * sizeof(T));
    done += n;
  }
}

template <class T>
void quantise_row(const float* px, int width, bool alpha, T* out) {
  const SrgbQuantizer& q = SrgbQuantizer::instance();
  const std::size_t channels = alpha ? 4 : 3;
  for (int x = 0; x < width;) {
    quantise_pixel(q, px, alpha, out);
    const int run = equal_pixels(px, px + 4, width - x - 1);
    repeat_first_pixel(out, channels, std::size_t(run) + 1);  // the run's samples
    x += run + 1;
    px += 4 * std::size_t(run + 1);
    out += (std::size_t(run) + 1) * channels;
  }
}

// `count` copies of one pixel's `channels` samples.
template <class T>
void fill_pixels(T* out, const T* pixel, std::size_t channels, std::size_t count) {
  if (count == 0) return;
  std::memcpy(out, pixel, channels * sizeof(T));
  repeat_first_pixel(out, channels, count);
}

// Row y of a frame whose pixels outside the dirty set are its background (framebuffer.h): the
// dirty spans go through quantise_row, the rest takes `background`'s samples (the background
// pixel quantised once), so a frame of a few strokes reads only the floats its strokes touched.
template <class T>
void quantise_frame_row(const Framebuffer& fb, int y, bool alpha, const T* background, T* out) {
  const std::size_t channels = alpha ? 4 : 3;
  const float* row = fb.row(y);
  int x = 0;
  fb.for_each_dirty_span(y, [&](int x0, int x1) {
    x0 = std::clamp(x0, x, fb.width());
    x1 = std::clamp(x1, x0, fb.width());
    fill_pixels(out + std::size_t(x) * channels, background, channels, std::size_t(x0 - x));
    quantise_row(row + std::size_t(x0) * 4, x1 - x0, alpha, out + std::size_t(x0) * channels);
    x = x1;
  });
  fill_pixels(out + std::size_t(x) * channels, background, channels, std::size_t(fb.width() - x));
}

}  // namespace

void quantise_srgb8_row(const float* row, int width, bool alpha, std::uint8_t* out) {
  quantise_row(row, width, alpha, out);
}

void quantise_srgb16_row(const float* row, int width, bool alpha, std::uint16_t* out) {
  quantise_row(row, width, alpha, out);
}

namespace {

void write_png(const Framebuffer& fb, const fs::path& target, const FrameFileOptions& options) {
  PngFormat format;
  format.width = fb.width();
  format.height = fb.height();
  format.channels = options.alpha ? 4 : 3;
  format.bits = options.bits;
  format.dpi = options.dpi;
  if (options.png_compression == PngCompressionMode::kSmall) {
    format.compression.encoder = PngEncoder::kSmall;
  }
  AtomicFile file(target);
  PngWriter png(file, format);
  std::vector<std::uint16_t> row16(options.bits == 16 ? std::size_t(fb.width()) * 4 : 0);
  const std::size_t samples = std::size_t(fb.width()) * std::size_t(format.channels);
  // The background's samples, for the pixels outside the dirty set (quantise_frame_row).
  NDR_DCHECK(fb.clean_pixels_are_background());
  const Rgba& bg = fb.background();
  const float background[4] = {bg.r, bg.g, bg.b, bg.a};
  std::uint8_t background8[4];
  std::uint16_t background16[4];
  quantise_row(background, 1, options.alpha, background8);
  quantise_row(background, 1, options.alpha, background16);
  for (int y = 0; y < fb.height(); ++y) {
    if (options.bits == 16) {
      quantise_frame_row(fb, y, options.alpha, background16, row16.data());
      std::uint8_t* out = png.row();
      for (std::size_t i = 0; i < samples; ++i) {  // PNG's samples are big-endian
        out[2 * i] = static_cast<std::uint8_t>(row16[i] >> 8);
        out[2 * i + 1] = static_cast<std::uint8_t>(row16[i] & 0xff);
      }
    } else {
      quantise_frame_row(fb, y, options.alpha, background8, png.row());
    }
    png.write_row();
  }
  png.finish();
  file.commit();
}

}  // namespace

void write_frame(const Framebuffer& framebuffer, const fs::path& target,
                 const FrameFileOptions& options) {
  if (options.format != ImageFormat::kExr && options.bits != 8 && options.bits != 16) {
    throw InputError("--bits: PNG frames have 8 or 16 bits per channel, not " +
                     std::to_string(options.bits));
  }
  NDR_DCHECK(options.format == ImageFormat::kPng || options.format == ImageFormat::kExr ||
             options.format == ImageFormat::kTiff);
  if (options.format == ImageFormat::kPng) {
    write_png(framebuffer, target, options);
  } else {
    image_io().write_frame(framebuffer, target, options);  // EXR, TIFF: OpenImageIO
  }
}

}  // namespace ndr
