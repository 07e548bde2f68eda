#include <ndrender/compare/image_compare.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/image_io.h>
#include <ndrender/encode/png_structure.h>
#include <ndrender/encode/png_writer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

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
int z_channel_of(const FloatImage& image) {
  if (image.z_channel >= 0) return image.z_channel;
  for (int c = 0; c < image.channels; ++c) {
    if (image.channel_names.size() > std::size_t(c) && image.channel_names[c] == "Z") return c;
  }
  return -1;
}
}  // namespace

ImageDifference compare_images(const FloatImage& actual, const FloatImage& reference,
                               const CompareTolerance& tolerance) {
  ImageDifference d;
  d.pixels = std::int64_t(reference.width) * reference.height;
  if (actual.width != reference.width || actual.height != reference.height ||
      actual.channels != reference.channels) {
    d.comparable = false;
    d.problem = "size differs: " + std::to_string(actual.width) + "×" +
                std::to_string(actual.height) + "×" + std::to_string(actual.channels) +
                " channels, reference " + std::to_string(reference.width) + "×" +
                std::to_string(reference.height) + "×" + std::to_string(reference.channels);
    return d;
  }
  const int nc = reference.channels;
  const int z = z_channel_of(reference);
  const int colour_end = z >= 0 ? std::min(nc, z) : nc;  // Z is compared on its own terms
  const float fail = float(tolerance.fail);
  double total = 0;
  float max_error = 0;
  std::int64_t failing = 0;
  const float* pa = actual.pixels.data();
  const float* pr = reference.pixels.data();
  for (int y = 0; y < reference.height; ++y) {
    for (int x = 0; x < reference.width; ++x, pa += nc, pr += nc) {
      bool failed = false;
      for (int c = 0; c < colour_end; ++c) {
        // As ImageBufAlgo::compare: samples that are both NaN or both the same infinity agree.
        if (!std::isfinite(pa[c]) || !std::isfinite(pr[c])) {
          if (std::isnan(pa[c]) == std::isnan(pr[c]) && (std::isnan(pa[c]) || pa[c] == pr[c]))
            continue;
          failed = true;
          continue;
        }
        const float e = std::abs(pa[c] - pr[c]);
        total += e;
        if (e > max_error) {
          max_error = e;
          d.max_x = x;
          d.max_y = y;
          d.max_channel = c;
        }
        if (e > fail) failed = true;
      }
      if (!failed && z >= 0) {
        // Depth (see the header): one side empty (+∞) and not the other, or far apart.
        const float za = pa[z], zb = pr[z];
        const bool empty_a = std::isinf(za), empty_b = std::isinf(zb);
        failed = empty_a != empty_b ||
                 (!empty_a && std::abs(za - zb) > fail * std::max(1.0f, std::abs(zb)));
      }
      if (failed) ++failing;
    }
  }
  d.failing_pixels = failing;
  d.max_error = max_error;
  const double samples = double(d.pixels) * colour_end;
  d.mean_error = samples > 0 ? total / samples : 0.0;
  d.passed = double(d.failing_pixels) <= tolerance.fail_percent / 100.0 * double(d.pixels);
  return d;
}

FloatImage read_image(const fs::path& path) {
  // A cut-off PNG is refused before libpng reads it (and prints its own lines; png_structure.h).
  if (const auto problem = png_structure_problem(path)) {
    throw InputError(SourceLocation{path.string(), 0, 0, {}}, "cannot read the image: " + *problem);
  }
  return image_io().read_image(path);
}

void write_difference_image(const FloatImage& actual, const FloatImage& reference,
                            const fs::path& target) {
  const int width = std::max(actual.width, reference.width);
  const int height = std::max(actual.height, reference.height);
  const int channels = std::min({3, actual.channels, reference.channels});
  std::vector<float> pa(channels), pr(channels);
  std::vector<std::uint8_t> out(std::size_t(width) * height * 3, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // Outside an image its values count as 0 (so a size change shows as the other image).
      for (int c = 0; c < channels; ++c) {
        pa[c] = x < actual.width && y < actual.height ? actual.at(x, y, c) : 0.0f;
        pr[c] = x < reference.width && y < reference.height ? reference.at(x, y, c) : 0.0f;
      }
      for (int c = 0; c < 3; ++c) {
        const int k = std::min(c, channels - 1);  // a grey image shows its one channel in all three
        const float v = std::clamp(std::abs(pa[k] - pr[k]) * kDiffGain, 0.0f, 1.0f);
        out[(std::size_t(y) * width + x) * 3 + c] = static_cast<std::uint8_t>(v * 255.0f + 0.5f);
      }
    }
  }
  PngFormat format;
  format.width = width;
  format.height = height;
  format.channels = 3;
  write_png_file(target, format, out.data());
}

}  // namespace ndr
