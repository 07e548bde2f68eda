#pragma once
// LinePlot: a small 2-D line chart (axes, ticks, grid, labels, legend) drawn by the project with
// OpenImageIO, for the Gaussian experiment's plot (like the paper's Fig. 3); each series' minimum
// is ringed. Lines and markers are
// anti-aliased by exact coverage (lines) and 4×4 supersampling (markers); text goes through
// ImageBufAlgo::render_text with the DejaVuSans font (Debian's fonts-dejavu-core).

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

// Draws the plot into an RGB float image (through the image I/O module, encode/image_io.h, for
// its text). Throws OutputError if no font can be loaded.
FloatImage render_line_plot(const LinePlot& plot);

// render_line_plot, written atomically as an 8-bit PNG (encode/png_writer.h). Throws
// OutputError.
void write_line_plot(const std::filesystem::path& png, const LinePlot& plot);

// The colour of series i: a qualitative palette that stays distinct in greyscale print.
std::array<float, 3> plot_color(size_t i);

}  // namespace ndr
