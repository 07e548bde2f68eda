#pragma once
// LinePlot: a small 2-D line chart (axes, ticks, grid, labels, legend) for the Gaussian
// experiment's plot (like the paper's Fig. 3); each series' minimum is ringed. Drawn by the
// project with cairo onto an image surface: anti-aliased lines, markers and rectangles (cairo's
// coverage, 8 bits), blended in the sRGB-encoded values, and text in the overlay's font
// (overlay/text_font.h: DejaVu Sans from its file, the same font options), placed by the height
// of its capitals so that a label's letters do not move it.

#include <ndrender/encode/float_image.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace ndr {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length; drawn as a polyline with a marker at every point
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<double> x_markers;  // dashed vertical guide lines (e.g. x = 0.5)
  int width = 1000;
  int height = 600;
};

// "Nice" tick positions covering [lo, hi] with about `target` steps of 1, 2, 2.5 or 5 × 10^k.
std::vector<double> nice_ticks(double lo, double hi, int target);

// Draws the plot into an RGB float image, values in [0, 1] (the 8-bit codes over 255). Throws
// Error (exit code 3) if the font cannot be loaded (overlay/text_font.h).
FloatImage render_line_plot(const LinePlot& plot);

// render_line_plot, written atomically as an 8-bit PNG (encode/png_writer.h). Throws
// OutputError.
void write_line_plot(const std::filesystem::path& png, const LinePlot& plot);

// The colour of series i: a qualitative palette that stays distinct in greyscale print.
std::array<float, 3> plot_color(size_t i);

}  // namespace ndr
