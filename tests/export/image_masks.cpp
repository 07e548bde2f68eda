#include "image_masks.h"

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <stdexcept>

namespace ndr::test {

Image read_image(const std::filesystem::path& path) {
  OIIO::ImageBuf buf(path.string());
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    throw std::runtime_error("cannot read " + path.string() + ": " + buf.geterror());
  }
  Image im;
  im.width = buf.spec().width;
  im.height = buf.spec().height;
  im.channels = std::min(3, buf.spec().nchannels);
  im.pixels.resize(std::size_t(im.width) * im.height * im.channels);
  OIIO::ROI roi = buf.roi();
  roi.chbegin = 0;
  roi.chend = im.channels;
  buf.get_pixels(roi, OIIO::TypeDesc::FLOAT, im.pixels.data());
  return im;
}

Image to_linear(const Image& srgb) {
  Image out = srgb;
  for (float& v : out.pixels)
    v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  return out;
}

std::size_t Mask::count() const {
  std::size_t n = 0;
  for (auto v : on) n += v;
  return n;
}

Eigen::Vector3f corner_colour(const Image& im) {
  Eigen::Vector3f c;
  for (int k = 0; k < 3; ++k) c[k] = im.at(0, 0, std::min(k, im.channels - 1));
  return c;
}

Mask ink_mask(const Image& im, const Eigen::Vector3f& bg, float threshold) {
  Mask m{im.width, im.height, std::vector<unsigned char>(std::size_t(im.width) * im.height, 0)};
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      float d = 0;
      for (int k = 0; k < im.channels; ++k) d = std::max(d, std::abs(im.at(x, y, k) - bg[k]));
      m.on[std::size_t(y) * im.width + x] = d > threshold;
    }
  }
  return m;
}

Mask half_maximum_mask(const Image& im, const Eigen::Vector3f& bg, int radius, float floor) {
  std::vector<float> d(std::size_t(im.width) * im.height, 0.0f);
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      float v = 0;
      for (int k = 0; k < im.channels; ++k) v = std::max(v, std::abs(im.at(x, y, k) - bg[k]));
      d[std::size_t(y) * im.width + x] = v;
    }
  }
  Mask m{im.width, im.height, std::vector<unsigned char>(d.size(), 0)};
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      float peak = 0;
      for (int j = std::max(0, y - radius); j <= std::min(im.height - 1, y + radius); ++j) {
        for (int i = std::max(0, x - radius); i <= std::min(im.width - 1, x + radius); ++i) {
          peak = std::max(peak, d[std::size_t(j) * im.width + i]);
        }
      }
      const std::size_t at = std::size_t(y) * im.width + x;
      m.on[at] = peak > floor && d[at] > 0.5f * peak;
    }
  }
  return m;
}

double intersection_over_union(const Mask& a, const Mask& b) {
  if (a.width != b.width || a.height != b.height) return 0;
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < a.on.size(); ++i) {
    inter += a.on[i] && b.on[i];
    uni += a.on[i] || b.on[i];
  }
  return uni == 0 ? 1.0 : double(inter) / double(uni);
}

void write_mask(const Mask& m, const std::filesystem::path& path) {
  OIIO::ImageSpec spec(m.width, m.height, 1, OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> px(m.on.size());
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = m.on[i] ? 255 : 0;
  OIIO::ImageBuf buf(spec, px.data());
  buf.write(path.string());
}

Eigen::Vector2d ink_centroid(const Image& im, const Eigen::Vector3f& bg) {
  double total = 0, sx = 0, sy = 0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      double v = 0;
      for (int k = 0; k < im.channels; ++k) v += std::abs(im.at(x, y, k) - bg[k]);
      total += v;
      sx += v * (x + 0.5);
      sy += v * (y + 0.5);
    }
  }
  return total > 0 ? Eigen::Vector2d(sx / total, sy / total) : Eigen::Vector2d(-1, -1);
}

}  // namespace ndr::test
