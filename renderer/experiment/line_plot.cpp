#include <cairo.h>
#include <ndrender/core/error.h>
#include <ndrender/encode/png_writer.h>
#include <ndrender/experiment/line_plot.h>
#include <ndrender/overlay/cairo_deleters.h>
#include <ndrender/overlay/text_font.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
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

namespace {

const Color kInk = {0.15f, 0.15f, 0.15f};
const Color kGrid = {0.88f, 0.88f, 0.88f};
const Color kGuide = {0.45f, 0.45f, 0.45f};
const Color kLegendRim = {0.75f, 0.75f, 0.75f};
const Color kWhite = {1.0f, 1.0f, 1.0f};

// Text sizes in pixels (the em square, as cairo_set_font_size takes it).
constexpr double kTitleSize = 19, kTickSize = 14, kAxisLabelSize = 16, kLegendSize = 15;
constexpr double kLineWidth = 2.2;
constexpr double kMarkerRim = 5.2, kMarkerRadius = 3.8;  // white rim, then the series colour
constexpr double kLegendRow = 26;

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgb(cr, c[0], c[1], c[2]); }

void fill_rect(cairo_t* cr, double x0, double y0, double x1, double y1, const Color& c) {
  set_color(cr, c);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_fill(cr);
}

double text_width(cairo_t* cr, const std::string& text, double size) {
  set_overlay_font(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, text.c_str(), &te);
  return te.x_advance;
}

// The height of the font's capitals (and digits) at `size`: text is placed by them, so that a
// label's place does not depend on its letters.
double cap_height(cairo_t* cr, double size) {
  set_overlay_font(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, "H", &te);
  return -te.y_bearing;
}

enum class AlignX { kLeft, kCenter, kRight };
enum class AlignY { kCapTop, kCapMiddle };

// `text` with its advance aligned on x and its capitals' top or middle on y.
void show_text(cairo_t* cr, const std::string& text, double size, double x, double y, AlignX ax,
               AlignY ay) {
  if (text.empty()) return;
  const double width = text_width(cr, text, size);
  const double cap = cap_height(cr, size);
  const double left = ax == AlignX::kLeft ? x : ax == AlignX::kCenter ? x - width / 2 : x - width;
  const double baseline = ay == AlignY::kCapTop ? y + cap : y + cap / 2;
  set_color(cr, kInk);
  cairo_move_to(cr, left, baseline);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

std::string tick_label(double v, double step) {
  // As many decimals as the step needs to be exact (0.05 → 2, 2.5 → 1, 5 → 0).
  int decimals = 0;
  while (decimals < 12) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
    ++decimals;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-9 ? 0.0 : v);
  return buf;
}

// Where the plot goes: the axes' box in pixels, the data range it shows and its ticks, and the
// legend's box to the right of it.
struct PlotFrame {
  double left = 0, right = 0, top = 0, bottom = 0;
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  std::vector<double> xt, yt;
  double legend_x = 0, legend_y = 0, legend_w = 0, legend_h = 0;

  double sx(double x) const { return left + (x - xlo) / (xhi - xlo) * (right - left); }
  double sy(double y) const { return bottom - (y - ylo) / (yhi - ylo) * (bottom - top); }
};

PlotFrame plot_frame(cairo_t* cr, const LinePlot& plot) {
  PlotFrame f;
  // Legend width from the longest label, so long method names never overlap the plot.
  double legend_text = 0;
  for (const PlotSeries& s : plot.series)
    legend_text = std::max(legend_text, std::ceil(text_width(cr, s.label, kLegendSize)));
  f.legend_w = legend_text + 62;
  f.left = 92;
  f.right = plot.width - f.legend_w - 40;
  f.top = 56;
  f.bottom = plot.height - 68;
  f.legend_x = f.right + 24;
  f.legend_y = f.top;
  f.legend_h = 14 + kLegendRow * static_cast<double>(plot.series.size());

  // Data range: x as given; y padded by 6% and widened to nice ticks; distances start at 0
  // when the data are close to it.
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  for (const PlotSeries& s : plot.series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      xlo = std::min(xlo, s.x[i]);
      xhi = std::max(xhi, s.x[i]);
      if (std::isfinite(s.y[i])) {
        ylo = std::min(ylo, s.y[i]);
        yhi = std::max(yhi, s.y[i]);
      }
    }
  }
  if (!(xhi > xlo)) xhi = xlo + 1;
  if (!(yhi > ylo)) yhi = ylo + 1;
  const double pad = 0.06 * (yhi - ylo);
  if (ylo >= 0 && ylo - pad < 0.25 * (yhi - ylo))
    ylo = 0;
  else
    ylo -= pad;
  yhi += pad;
  f.yt = nice_ticks(ylo, yhi, 6);
  f.xt = nice_ticks(xlo, xhi, 10);
  f.ylo = f.yt.front();
  f.yhi = f.yt.back();
  f.xlo = std::min(xlo, f.xt.front());
  f.xhi = std::max(xhi, f.xt.back());
  return f;
}

// Marker k's outline around (cx, cy), of radius r: circle, square, diamond, triangle up,
// triangle down, plus.
void marker_path(cairo_t* cr, size_t k, double cx, double cy, double r) {
  const double tri = 1.8 * r / 1.9;  // the triangles' half base
  switch (k % 6) {
    case 0:
      cairo_new_sub_path(cr);
      cairo_arc(cr, cx, cy, r, 0, 2 * M_PI);
      break;
    case 1:
      cairo_rectangle(cr, cx - 0.85 * r, cy - 0.85 * r, 1.7 * r, 1.7 * r);
      break;
    case 2:
      cairo_move_to(cr, cx, cy - 1.2 * r);
      cairo_line_to(cr, cx + 1.2 * r, cy);
      cairo_line_to(cr, cx, cy + 1.2 * r);
      cairo_line_to(cr, cx - 1.2 * r, cy);
      break;
    case 3:
    case 4: {
      const double s = k % 6 == 3 ? 1 : -1;  // apex up (−y) or down
      cairo_move_to(cr, cx, cy - s * r);
      cairo_line_to(cr, cx + tri, cy + s * 0.8 * r);
      cairo_line_to(cr, cx - tri, cy + s * 0.8 * r);
      break;
    }
    default: {
      const double a = 0.35 * r;
      cairo_rectangle(cr, cx - r, cy - a, 2 * r, 2 * a);
      cairo_rectangle(cr, cx - a, cy - r, 2 * a, r - a);
      cairo_rectangle(cr, cx - a, cy + a, 2 * a, r - a);
      break;
    }
  }
  cairo_close_path(cr);
}

// Series k's marker with its white rim.
void draw_marker(cairo_t* cr, size_t k, double cx, double cy) {
  marker_path(cr, k, cx, cy, kMarkerRim);
  set_color(cr, kWhite);
  cairo_fill(cr);
  marker_path(cr, k, cx, cy, kMarkerRadius);
  set_color(cr, plot_color(k));
  cairo_fill(cr);
}

void draw_grid(cairo_t* cr, const PlotFrame& f, const LinePlot& plot) {
  for (double t : f.yt) fill_rect(cr, f.left, f.sy(t) - 0.5, f.right, f.sy(t) + 0.5, kGrid);
  for (double t : f.xt) fill_rect(cr, f.sx(t) - 0.5, f.top, f.sx(t) + 0.5, f.bottom, kGrid);
  const double dash[] = {5, 5};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.4);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  set_color(cr, kGuide);
  for (double xm : plot.x_markers) {
    cairo_move_to(cr, f.sx(xm), f.top);
    cairo_line_to(cr, f.sx(xm), f.bottom);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

// Lines first (broken where a value is not finite), then markers on top, then a ring around each
// series' minimum.
void draw_series(cairo_t* cr, const PlotFrame& f, const LinePlot& plot) {
  cairo_set_line_width(cr, kLineWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    for (size_t i = 1; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
      if (i == 1 || !std::isfinite(s.y[i - 2]))
        cairo_move_to(cr, f.sx(s.x[i - 1]), f.sy(s.y[i - 1]));
      cairo_line_to(cr, f.sx(s.x[i]), f.sy(s.y[i]));
    }
    set_color(cr, plot_color(k));
    cairo_stroke(cr);
  }
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (std::isfinite(s.y[i])) draw_marker(cr, k, f.sx(s.x[i]), f.sy(s.y[i]));
    }
  }
  cairo_set_line_width(cr, 1.5);
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    size_t best = s.y.size();
    for (size_t i = 0; i < s.y.size(); ++i) {
      if (std::isfinite(s.y[i]) && (best == s.y.size() || s.y[i] < s.y[best])) best = i;
    }
    if (best == s.y.size()) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, f.sx(s.x[best]), f.sy(s.y[best]), 8.25, 0, 2 * M_PI);
    set_color(cr, plot_color(k));
    cairo_stroke(cr);
  }
}

// The axes' box and ticks; the legend's box with each series' line and marker.
void draw_axes_and_legend(cairo_t* cr, const PlotFrame& f, const LinePlot& plot) {
  fill_rect(cr, f.left - 0.75, f.top, f.left + 0.75, f.bottom, kInk);
  fill_rect(cr, f.right - 0.75, f.top, f.right + 0.75, f.bottom, kInk);
  fill_rect(cr, f.left, f.top - 0.75, f.right, f.top + 0.75, kInk);
  fill_rect(cr, f.left - 0.75, f.bottom - 0.75, f.right + 0.75, f.bottom + 0.75, kInk);
  for (double t : f.yt) fill_rect(cr, f.left - 6, f.sy(t) - 0.6, f.left, f.sy(t) + 0.6, kInk);
  for (double t : f.xt) fill_rect(cr, f.sx(t) - 0.6, f.bottom, f.sx(t) + 0.6, f.bottom + 6, kInk);

  const double lx = f.legend_x, ly = f.legend_y;
  fill_rect(cr, lx - 0.5, ly - 0.5, lx + f.legend_w + 0.5, ly + f.legend_h + 0.5, kLegendRim);
  fill_rect(cr, lx + 0.5, ly + 0.5, lx + f.legend_w - 0.5, ly + f.legend_h - 0.5, kWhite);
  cairo_set_line_width(cr, kLineWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const double y = ly + 20 + kLegendRow * static_cast<double>(k);
    cairo_move_to(cr, lx + 10, y);
    cairo_line_to(cr, lx + 40, y);
    set_color(cr, plot_color(k));
    cairo_stroke(cr);
    draw_marker(cr, k, lx + 25, y);
  }
}

// The title, the tick labels, the axis labels (the y label reads bottom to top) and the legend's
// labels.
void draw_text(cairo_t* cr, const PlotFrame& f, const LinePlot& plot) {
  const double mid_x = (f.left + f.right) / 2, mid_y = (f.top + f.bottom) / 2;
  show_text(cr, plot.title, kTitleSize, mid_x, 21, AlignX::kCenter, AlignY::kCapTop);
  for (double t : f.xt) {
    show_text(cr, tick_label(t, f.xt[1] - f.xt[0]), kTickSize, f.sx(t), f.bottom + 11,
              AlignX::kCenter, AlignY::kCapTop);
  }
  for (double t : f.yt) {
    show_text(cr, tick_label(t, f.yt[1] - f.yt[0]), kTickSize, f.left - 10, f.sy(t), AlignX::kRight,
              AlignY::kCapMiddle);
  }
  show_text(cr, plot.x_label, kAxisLabelSize, mid_x, f.bottom + 38, AlignX::kCenter,
            AlignY::kCapTop);
  for (size_t k = 0; k < plot.series.size(); ++k) {
    show_text(cr, plot.series[k].label, kLegendSize, f.legend_x + 50,
              f.legend_y + 20 + kLegendRow * static_cast<double>(k), AlignX::kLeft,
              AlignY::kCapMiddle);
  }
  cairo_save(cr);
  cairo_translate(cr, 25, mid_y);
  cairo_rotate(cr, -M_PI / 2);
  show_text(cr, plot.y_label, kAxisLabelSize, 0, 0, AlignX::kCenter, AlignY::kCapMiddle);
  cairo_restore(cr);
}

}  // namespace

FloatImage render_line_plot(const LinePlot& plot) {
  std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, plot.width, plot.height));
  {
    std::unique_ptr<cairo_t, CairoContextDeleter> cr(cairo_create(surface.get()));
    set_color(cr.get(), kWhite);
    cairo_paint(cr.get());
    const PlotFrame frame = plot_frame(cr.get(), plot);
    draw_grid(cr.get(), frame, plot);
    draw_series(cr.get(), frame, plot);
    draw_axes_and_legend(cr.get(), frame, plot);
    draw_text(cr.get(), frame, plot);
    throw_if_drawing_failed(cr.get(), "the plot");
  }
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  FloatImage image;
  image.width = plot.width;
  image.height = plot.height;
  image.channels = 3;
  image.channel_names = {"R", "G", "B"};
  image.pixels.resize(std::size_t(plot.width) * std::size_t(plot.height) * 3);
  float* out = image.pixels.data();
  for (int y = 0; y < plot.height; ++y) {
    // CAIRO_FORMAT_RGB24: one native-endian 32-bit word per pixel, 0x00RRGGBB.
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::ptrdiff_t(y) * stride);
    for (int x = 0; x < plot.width; ++x) {
      *out++ = static_cast<float>((row[x] >> 16) & 0xff) / 255.0f;
      *out++ = static_cast<float>((row[x] >> 8) & 0xff) / 255.0f;
      *out++ = static_cast<float>(row[x] & 0xff) / 255.0f;
    }
  }
  return image;
}

void write_line_plot(const std::filesystem::path& png, const LinePlot& plot) {
  const FloatImage image = render_line_plot(plot);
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
