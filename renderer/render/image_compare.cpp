#include "render/image_compare.h"

#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "render/atomic_image_output.h"
#include "render/oiio_message.h"
#include "render/png_structure.h"

namespace ndr {

namespace fs = std::filesystem;

std::string ImageDifference::summary() const {
  if (!comparable) return problem;
  char text[256];
  const double percent = pixels > 0 ? 100.0 * double(failing_pixels) / double(pixels) : 0.0;
  std::snprintf(text, sizeof text,
                "%lld of %lld pixels (%.3g %%) differ; max difference %.4g at (%d, %d) channel %d",
                static_cast<long long>(failing_pixels), static_cast<long long>(pixels), percent,
                max_error, max_x, max_y, max_channel);
  return text;
}

namespace {
int z_channel_of(const OIIO::ImageSpec& spec) {
  if (spec.z_channel >= 0) return spec.z_channel;
  for (int c = 0; c < spec.nchannels; ++c) {
    if (spec.channelnames.size() > std::size_t(c) && spec.channelnames[c] == "Z") return c;
  }
  return -1;
}

// Pixels whose depth differs (see the header), added to the colour comparison's failures.
std::int64_t failing_depth_pixels(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, int z,
                                  double fail, const std::vector<bool>& colour_failed) {
  const OIIO::ImageSpec& spec = a.spec();
  std::vector<float> za(std::size_t(spec.width) * spec.height), zb(za.size());
  const OIIO::ROI roi(spec.x, spec.x + spec.width, spec.y, spec.y + spec.height, 0, 1, z, z + 1);
  a.get_pixels(roi, OIIO::TypeDesc::FLOAT, za.data());
  b.get_pixels(roi, OIIO::TypeDesc::FLOAT, zb.data());
  std::int64_t extra = 0;
  for (std::size_t i = 0; i < za.size(); ++i) {
    const bool empty_a = std::isinf(za[i]), empty_b = std::isinf(zb[i]);
    const bool differs =
        empty_a != empty_b ||
        (!empty_a && std::abs(za[i] - zb[i]) > fail * std::max(1.0f, std::abs(zb[i])));
    if (differs && !colour_failed[i]) ++extra;
  }
  return extra;
}
}  // namespace

ImageDifference compare_images(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& reference,
                               const CompareTolerance& tolerance) {
  ImageDifference d;
  const OIIO::ImageSpec& a = actual.spec();
  const OIIO::ImageSpec& r = reference.spec();
  d.pixels = std::int64_t(r.width) * r.height;
  if (a.width != r.width || a.height != r.height || a.nchannels != r.nchannels) {
    d.comparable = false;
    d.problem = "size differs: " + std::to_string(a.width) + "×" + std::to_string(a.height) + "×" +
                std::to_string(a.nchannels) + " channels, reference " + std::to_string(r.width) +
                "×" + std::to_string(r.height) + "×" + std::to_string(r.nchannels);
    return d;
  }
  const int z = z_channel_of(r);
  OIIO::ROI colour = reference.roi();
  if (z >= 0) colour.chend = std::min(colour.chend, z);  // Z is compared on its own terms
  const auto result = OIIO::ImageBufAlgo::compare(actual, reference, float(tolerance.fail),
                                                  float(tolerance.fail), colour);
  d.failing_pixels = static_cast<std::int64_t>(result.nfail);
  d.max_error = result.maxerror;
  d.max_x = result.maxx;
  d.max_y = result.maxy;
  d.max_channel = result.maxc;
  d.mean_error = result.meanerror;
  if (z >= 0) {
    // Which pixels already failed on colour, so none is counted twice.
    std::vector<bool> failed(std::size_t(d.pixels), false);
    std::vector<float> pa(std::size_t(d.pixels) * (colour.chend - colour.chbegin)), pr(pa.size());
    actual.get_pixels(colour, OIIO::TypeDesc::FLOAT, pa.data());
    reference.get_pixels(colour, OIIO::TypeDesc::FLOAT, pr.data());
    const int nc = colour.chend - colour.chbegin;
    for (std::size_t i = 0; i < failed.size(); ++i) {
      for (int c = 0; c < nc; ++c) {
        if (std::abs(pa[i * nc + c] - pr[i * nc + c]) > tolerance.fail) failed[i] = true;
      }
    }
    d.failing_pixels += failing_depth_pixels(actual, reference, z, tolerance.fail, failed);
  }
  d.passed = double(d.failing_pixels) <= tolerance.fail_percent / 100.0 * double(d.pixels);
  return d;
}

OIIO::ImageBuf read_image(const fs::path& path) {
  // A cut-off PNG is refused before libpng reads it (and prints its own lines; png_structure.h).
  if (const auto problem = png_structure_problem(path)) {
    throw InputError(SourceLocation{path.string(), 0, 0, {}}, "cannot read the image: " + *problem);
  }
  OIIO::ImageBuf image(path.string());
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    const std::string why = image.geterror();
    throw InputError(SourceLocation{path.string(), 0, 0, {}},
                     "cannot read the image: " +
                         (why.empty() ? "not an image OpenImageIO can read" : oiio_message(why)));
  }
  return image;
}

void write_difference_image(const OIIO::ImageBuf& actual, const OIIO::ImageBuf& reference,
                            const fs::path& target) {
  const int width = std::max(actual.spec().width, reference.spec().width);
  const int height = std::max(actual.spec().height, reference.spec().height);
  const int channels = std::min({3, actual.spec().nchannels, reference.spec().nchannels});
  OIIO::ImageBuf diff(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8));
  std::vector<float> pa(channels), pr(channels);
  std::vector<std::uint8_t> out(std::size_t(width) * height * 3, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // Outside an image its values count as 0 (so a size change shows as the other image).
      for (int c = 0; c < channels; ++c) {
        pa[c] = x < actual.spec().width && y < actual.spec().height ? actual.getchannel(x, y, 0, c)
                                                                    : 0.0f;
        pr[c] = x < reference.spec().width && y < reference.spec().height
                    ? reference.getchannel(x, y, 0, c)
                    : 0.0f;
      }
      for (int c = 0; c < 3; ++c) {
        const int k = std::min(c, channels - 1);  // a grey image shows its one channel in all three
        const float v = std::clamp(std::abs(pa[k] - pr[k]) * kDiffGain, 0.0f, 1.0f);
        out[(std::size_t(y) * width + x) * 3 + c] = static_cast<std::uint8_t>(v * 255.0f + 0.5f);
      }
    }
  }
  diff.set_pixels(diff.roi(), OIIO::TypeDesc::UINT8, out.data());
  write_image_atomically(diff, target, OIIO::TypeDesc::UINT8);
}

}  // namespace ndr
