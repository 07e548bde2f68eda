#include <ndrender/encode/image_io.h>
#include <ndrender/encode/png_writer.h>
#include <ndrender/experiment/line_plot.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ndr {

using Color = std::array<float, 3>;

std::array<float, 3> plot_color(size_t i) {
  static const Color kPalette[] = {
      {0.12f, 0.39f, 0.72f},  // blue
      {0.84f, 0.15f, 0.16f},  // red
      {0.17f, 0.60f, 0.17f},  // green
      {0.55f, 0.34f, 0.75f},  // purple
      {0.95f, 0.50f, 0.05f},  // orange
      {0.10f, 0.70f, 0.78f},  // cyan
      {0.55f, 0.35f, 0.25f},  // brown
      {0.90f, 0.40f, 0.70f},  // pink
  };
  return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  // k·step from integers, not a running sum, so that 0.1·3 prints as 0.3.
  std::vector<double> ticks;
  const long first = static_cast<long>(std::floor(lo / step + 1e-9));
  const long last = static_cast<long>(std::ceil(hi / step - 1e-9));
  for (long k = first; k <= last; ++k) ticks.push_back(static_cast<double>(k) * step);
  return ticks;
}

FloatImage render_line_plot(const LinePlot& plot) { return image_io().render_line_plot(plot); }

void write_line_plot(const std::filesystem::path& png, const LinePlot& plot) {
  const FloatImage image = render_line_plot(plot);
  // 8 bits as OpenImageIO converts float to uint8: v·255 rounded, clamped to [0, 255].
  std::vector<std::uint8_t> bytes(image.pixels.size());
  std::transform(image.pixels.begin(), image.pixels.end(), bytes.begin(), [](float v) {
    return static_cast<std::uint8_t>(std::clamp(v * 255.0f + 0.5f, 0.0f, 255.0f));
  });
  PngFormat format;
  format.width = image.width;
  format.height = image.height;
  format.channels = 3;
  write_png_file(png, format, bytes.data());
}

}  // namespace ndr
